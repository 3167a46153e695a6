<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name></name>
    <message>
        <location filename="../../calib_gui/app.py" line="102"/>
        <source>Unexpected error</source>
        <extracomment>What --tab shows first: a tab&apos;s index (&quot;guided&quot;: the Positioner tab in guided mode). Title of the dialog that shows a bug&apos;s traceback (BaseCal keeps running).</extracomment>
        <translation>意外错误</translation>
    </message>
    <message>
        <location filename="../../calib_gui/app.py" line="104"/>
        <source>BaseCal keeps running; your session is unchanged.</source>
        <translation>BaseCal 仍在运行；您的会话未受影响。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/app.py" line="105"/>
        <source>Details are in {0}.</source>
        <translation>详细信息见 {0}。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="60"/>
        <source>Export results into</source>
        <extracomment>Folder under the session&apos;s folder that Export writes into (unless another was chosen).</extracomment>
        <translation>导出结果到</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="89"/>
        <source>Export failed: nothing solved ({0})</source>
        <translation>导出失败：没有可用的求解结果（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="143"/>
        <location filename="../../calib_gui/dialogs/export.py" line="94"/>
        <source>Export failed: {0}</source>
        <translation>导出失败：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="69"/>
        <source>Compare with controller backup</source>
        <extracomment>Table columns of the comparison.</extracomment>
        <translation>与控制器备份比较</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="74"/>
        <source>{n} frames compared, {m} moved beyond 2 sigma. Nothing is written until you export.</source>
        <translation>已比较 {n} 个坐标系，其中 {m} 个移动超过 2σ。导出前不会写入任何内容。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="91"/>
        <source>Export with patched backup</source>
        <translation>导出并附上修补后的备份</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="101"/>
        <source>Controller backup files (or cancel to pick a folder)</source>
        <translation>控制器备份文件（或取消以选择文件夹）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="106"/>
        <source>Controller backup folder</source>
        <translation>控制器备份文件夹</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="123"/>
        <source>Compare failed: nothing solved ({0})</source>
        <translation>比对失败：没有求解结果（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="128"/>
        <source>Compare failed: {0}</source>
        <translation>比对失败：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="129"/>
        <source>Controller backup</source>
        <translation>控制器备份</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="144"/>
        <location filename="../../calib_gui/dialogs/export.py" line="95"/>
        <location filename="../../calib_gui/window/exporting.py" line="95"/>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="147"/>
        <source>Exported {0} files to {1}, {2} of them patched backup files and diffs</source>
        <translation>已导出 {0} 个文件到 {1}，其中 {2} 个为修补后的备份文件和差异</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="98"/>
        <source>Exported {0} files to {1}</source>
        <translation>已导出 {0} 个文件到 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="98"/>
        <source>Exported {0} file to {1}</source>
        <translation>已导出 {0} 个文件到 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="100"/>
        <source>(with {0} error(s))</source>
        <translation>（含 {0} 个错误）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="117"/>
        <source>Export written</source>
        <translation>导出完成</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="121"/>
        <source>{0} files written into the new folder:</source>
        <translation>已将 {0} 个文件写入新文件夹：</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="121"/>
        <source>1 file written into the new folder:</source>
        <translation>已将 1 个文件写入新文件夹：</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="141"/>
        <source>The results had {0} error(s): see the report.</source>
        <translation>结果中有 {0} 个错误：见报告。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="149"/>
        <source>&amp;Open folder</source>
        <translation>打开文件夹(&amp;O)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="151"/>
        <source>Show the new folder in the desktop&apos;s file manager</source>
        <translation>在桌面文件管理器中显示新文件夹</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="36"/>
        <source>&amp;README (getting started)</source>
        <extracomment>The repository&apos;s documentation (README at the top, the rest under docs/).</extracomment>
        <translation>自述文件 README（入门）(&amp;R)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="37"/>
        <source>&amp;Session file format</source>
        <translation>会话文件格式(&amp;S)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="38"/>
        <source>&amp;Controllers (frames into robot programs)</source>
        <translation>控制器（把坐标系写入机器人程序）(&amp;C)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="39"/>
        <source>Robot &amp;connections</source>
        <translation>机器人连接(&amp;C)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="41"/>
        <source>No licence chosen yet: the project&apos;s pyproject.toml names none, so no rights beyond reading the source are granted so far.</source>
        <translation>尚未选择许可证：项目的 pyproject.toml 中没有写明许可证，因此目前除阅读源代码外不授予任何权利。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="86"/>
        <source>(in the current tab)</source>
        <translation>（在当前选项卡中）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="96"/>
        <source>Keyboard shortcuts</source>
        <translation>键盘快捷键</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="100"/>
        <source>Action</source>
        <translation>操作</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="100"/>
        <source>Keys</source>
        <translation>按键</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="100"/>
        <source>Menu</source>
        <translation>菜单</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="111"/>
        <source>Read from the window&apos;s own actions: this list is always current.</source>
        <translation>直接读取窗口自身的操作：此列表始终是最新的。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="120"/>
        <source>&lt;p&gt;Base-frame calibration of coordinated multi-robot cells: positioner axes from touches at known joint angles, robot pairs from common points, the cell network.&lt;/p&gt;</source>
        <translation>&lt;p&gt;协调多机器人工作站的基坐标系标定：由已知关节角下的触碰点求变位机轴线，由公共点求机器人对，并求解整个工作站网络。&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="135"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="137"/>
        <source>&amp;Keyboard shortcuts…</source>
        <translation>键盘快捷键(&amp;K)…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="139"/>
        <source>Every keyboard shortcut of this window</source>
        <translation>本窗口的全部键盘快捷键</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="148"/>
        <source>not installed with this copy: {0}</source>
        <translation>此副本未安装：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="152"/>
        <source>Cannot open {0}</source>
        <translation>无法打开 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="157"/>
        <source>&amp;About BaseCal</source>
        <translation>关于 BaseCal(&amp;A)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="166"/>
        <source>About BaseCal</source>
        <translation>关于 BaseCal</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="30"/>
        <source>BaseCal sessions (*.yaml *.yml);;All files (*)</source>
        <translation>BaseCal 会话 (*.yaml *.yml);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="31"/>
        <source>Point files (*.csv *.txt);;All files (*)</source>
        <translation>点文件 (*.csv *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="32"/>
        <source>BaseCal sessions (*.yaml *.yml);;Point files (*.csv *.txt);;All files (*)</source>
        <translation>BaseCal 会话 (*.yaml *.yml);;点文件 (*.csv *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="158"/>
        <source>&amp;Positioner</source>
        <translation>变位机(&amp;P)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="159"/>
        <source>M&amp;ulti-robot</source>
        <translation>多机器人(&amp;U)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="160"/>
        <source>&amp;Cell</source>
        <translation>工作站(&amp;C)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="261"/>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="261"/>
        <source>Start BaseCal again now, in {0}? The session file is opened again; unsaved changes are asked about first.</source>
        <translation>现在以{0}重新启动 BaseCal？会话文件会重新打开；未保存的更改会先询问。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="275"/>
        <source>Could not start BaseCal again: start it yourself to use the new language</source>
        <translation>无法重新启动 BaseCal：请手动启动以使用新语言</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/docks.py" line="34"/>
        <source>3D view</source>
        <translation>三维视图</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/docks.py" line="46"/>
        <source>3D view unavailable: {0}</source>
        <translation>三维视图不可用：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="44"/>
        <source>&amp;New</source>
        <translation>新建(&amp;N)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="44"/>
        <source>Start a new session</source>
        <translation>开始新会话</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="45"/>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="45"/>
        <source>Open a session file</source>
        <translation>打开会话文件</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="46"/>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="46"/>
        <source>Save the session</source>
        <translation>保存会话</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="47"/>
        <source>Save &amp;As…</source>
        <translation>另存为(&amp;A)…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="47"/>
        <source>Save under a new name</source>
        <translation>以新名称保存</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="48"/>
        <source>&amp;Import points (CSV)…</source>
        <translation>导入点（CSV）(&amp;I)…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="49"/>
        <source>Append touches from a CSV file to the current axis table</source>
        <translation>把 CSV 文件中的触碰点追加到当前轴的表格</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="50"/>
        <source>&amp;Export</source>
        <translation>导出(&amp;E)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="51"/>
        <source>Write the results bundle (YAML, JSON, CSV, snippets, report) into a new folder under the session&apos;s exports folder, no questions asked</source>
        <translation>把结果包（YAML、JSON、CSV、代码片段、报告）写入会话导出文件夹下的新文件夹，不做询问</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="53"/>
        <source>Export &amp;To…</source>
        <translation>导出到(&amp;T)…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="54"/>
        <source>Choose the export folder (remembered for this session), then export</source>
        <translation>选择导出文件夹（本会话会记住），然后导出</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="55"/>
        <source>Compare with controller &amp;backup…</source>
        <translation>与控制器备份比较(&amp;B)…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="56"/>
        <source>Read a controller backup, show its frames next to the new calibration, and export with patched copies of the backup</source>
        <translation>读取控制器备份，把其中的坐标系与新标定并列显示，然后导出并附上修补后的备份副本</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="58"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="58"/>
        <source>Close BaseCal</source>
        <translation>关闭 BaseCal</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="62"/>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="64"/>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="66"/>
        <source>&amp;Record touch from the robot</source>
        <translation>从机器人记录触点(&amp;R)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="67"/>
        <source>Read the TCP and the positioner&apos;s joints from the controller into the selected row, then go to the next row</source>
        <translation>从控制器读取 TCP 和变位机关节值到所选行，然后转到下一行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="71"/>
        <source>Add row	Ctrl++</source>
        <translation>添加行	Ctrl++</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="72"/>
        <source>Remove rows	Ctrl+-</source>
        <translation>删除行	Ctrl+-</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="76"/>
        <source>Frame &amp;all (3D view)</source>
        <translation>显示全部（三维视图）(&amp;A)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="77"/>
        <source>Show the whole cell; the view follows the work again after the camera was moved</source>
        <translation>显示整个工作站；移动过视角后，视图重新跟随当前工作</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="78"/>
        <source>&amp;Frame the active positioner or pair</source>
        <translation>聚焦当前变位机或机器人对(&amp;F)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="79"/>
        <source>Frame what the current tab works on (done after every change unless the camera was moved)</source>
        <translation>聚焦当前选项卡正在处理的对象（每次修改后自动进行，除非移动过视角）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="83"/>
        <source>Label every touch in the 3D view</source>
        <translation>在三维视图中标注每个触碰点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="85"/>
        <source>Off: touch labels are drawn only when there are few (they hide each other)</source>
        <translation>关闭时：只有触碰点较少时才显示其标签（否则会互相遮挡）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="122"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="124"/>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="130"/>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="133"/>
        <source>Ce&amp;ll</source>
        <translation>工作站(&amp;L)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="138"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="105"/>
        <source>&amp;Language (applies at next start)</source>
        <translation>语言（下次启动时生效）(&amp;L)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="151"/>
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="155"/>
        <source> Con&amp;vention </source>
        <translation> 姿态约定(&amp;V) </translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="160"/>
        <source>name for the record</source>
        <translation>记录用姓名</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="161"/>
        <source>Operator: written into every export (results and report); remembered</source>
        <translation>操作员：写入每次导出（结果和报告）；会被记住</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="164"/>
        <source> Op&amp;erator </source>
        <translation> 操作员(&amp;E) </translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="247"/>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="248"/>
        <source>{0}[*] — BaseCal</source>
        <translation>{0}[*] — BaseCal</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/scene.py" line="100"/>
        <source>3D view not updated: {0}</source>
        <extracomment>The 3D view is redrawn this long after the last result (one redraw per pause in typing; a redraw itself takes ~5-10 ms in the 2-D fallback, ~4 ms with OpenGL, on the sample cells).</extracomment>
        <translation>三维视图未更新：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="257"/>
        <source>Language: {0}. It applies when BaseCal is started again.</source>
        <translation>语言：{0}。重新启动 BaseCal 后生效。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="56"/>
        <source>the new session</source>
        <translation>新会话</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="58"/>
        <source>Unsaved changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="58"/>
        <source>Save the changes to {0}?</source>
        <translation>保存对 {0} 的更改吗？</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="70"/>
        <source>Open session</source>
        <translation>打开会话</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="137"/>
        <location filename="../../calib_gui/window/files.py" line="86"/>
        <source>Cannot open</source>
        <extracomment>First start: this share of the screen&apos;s available area, at most MAX_FIRST_SIZE. How long a status-bar message stays (ms).</extracomment>
        <translation>无法打开</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="99"/>
        <source>Save session as</source>
        <translation>会话另存为</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="23"/>
        <source>File changed on disk</source>
        <translation>文件已在磁盘上被修改</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="24"/>
        <source>{0} was changed on disk since it was opened here (by another window or program).

Reload it (your unsaved changes here are lost), save yours under another name, or overwrite it (the other changes are lost)?</source>
        <translation>{0} 在此打开后已在磁盘上被修改（被其他窗口或程序）。

重新载入（此处未保存的修改将丢失）、另存为其他文件名，还是覆盖它（其他修改将丢失）？</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="27"/>
        <source>Reload</source>
        <translation>重新载入</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="28"/>
        <source>Save As…</source>
        <translation>另存为…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="29"/>
        <source>Overwrite</source>
        <translation>覆盖</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="47"/>
        <location filename="../../calib_gui/window/files.py" line="112"/>
        <source>Save failed: {0}</source>
        <translation>保存失败：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="50"/>
        <source>Not saved: {0} changed on disk</source>
        <translation>未保存：{0} 已在磁盘上被修改</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="113"/>
        <source>Save failed</source>
        <translation>保存失败</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="113"/>
        <source>{0}

Nothing was lost: the session is still open, and the old file is unchanged.</source>
        <translation>{0}

没有丢失任何内容：会话仍然打开，旧文件未被改动。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="120"/>
        <source>Import points</source>
        <translation>导入点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="132"/>
        <source>Add a positioner first: points are imported into an axis table</source>
        <translation>请先添加变位机：点会导入到某个轴的表格中</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="138"/>
        <source>Cannot import points</source>
        <translation>无法导入点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="75"/>
        <source>Copy all frames</source>
        <extracomment>The 4x4&apos;s font is this much smaller than the panel&apos;s [pt].</extracomment>
        <translation>复制全部坐标系</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="75"/>
        <source>Every frame, one pose per line, in the chosen convention</source>
        <translation>全部坐标系，每行一个位姿，采用所选约定</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="76"/>
        <location filename="../../calib_gui/panels/pair_results.py" line="74"/>
        <source>Copy 4x4</source>
        <translation>复制 4x4</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="76"/>
        <source>The selected frame as 4 tab-separated lines</source>
        <translation>所选坐标系，4 行，以制表符分隔</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="91"/>
        <source>Every base frame in the world ({0}&apos;s base)</source>
        <translation>世界坐标系中的全部基坐标系（{0} 的基座）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="91"/>
        <source>No world frame: add a robot</source>
        <translation>没有世界坐标系：请添加机器人</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="96"/>
        <location filename="../../calib_gui/panels/results.py" line="121"/>
        <source>Frame</source>
        <translation>坐标系</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="96"/>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="96"/>
        <source>sigma pos [{0}]</source>
        <translation>位置 σ [{0}]</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="96"/>
        <source>sigma rot [{0}]</source>
        <translation>旋转 σ [{0}]</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="104"/>
        <source>positioner (axis 1)</source>
        <translation>变位机（轴 1）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="104"/>
        <source>robot base</source>
        <translation>机器人基座</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="109"/>
        <source>1-sigma of the frame origin in the world</source>
        <translation>坐标系原点在世界坐标系中的 1σ</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/cell.py" line="51"/>
        <source>Coordinated motion: a plate point in every robot&apos;s base</source>
        <extracomment>Narrower than this (px), the frames table gets the tab&apos;s full width (its columns need ~800 px beside a ~420 px graph): at 1280x800 and 1366x768 with the 3D dock open the tab is ~940 px wide.</extracomment>
        <translation>协调运动：工作台上一点在各机器人基座中的坐标</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/cell.py" line="55"/>
        <source>Cell graph</source>
        <translation>工作站图</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="31"/>
        <source>in bad loop</source>
        <extracomment>Edge status -&gt; (colour, pen style, width, text shown after the label).</extracomment>
        <translation>在不一致闭环中</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="32"/>
        <source>SUSPECT</source>
        <translation>可疑</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="257"/>
        <location filename="../../calib_gui/views/cell_graph.py" line="33"/>
        <source>not solved</source>
        <translation>未求解</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="39"/>
        <source>{0}: consistent: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f})</source>
        <extracomment>Loop consistency -&gt; (symbol + word, colour). The core&apos;s loop lines (core.present.cell_graph.LOOP_TEXTS), listed for the translation tools; a test checks them.</extracomment>
        <translation>{0}：一致：工作点处 {1:.2f} {2}（预期 {3:.2f}），{4:.3f} {5}（预期 {6:.3f}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="40"/>
        <source>{0}: consistent: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f}); suspect: {7}</source>
        <translation>{0}：一致：工作点处 {1:.2f} {2}（预期 {3:.2f}），{4:.3f} {5}（预期 {6:.3f}）；可疑：{7}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="42"/>
        <source>{0}: INCONSISTENT: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f})</source>
        <translation>{0}：不一致：工作点处 {1:.2f} {2}（预期 {3:.2f}），{4:.3f} {5}（预期 {6:.3f}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="43"/>
        <source>{0}: INCONSISTENT: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f}); suspect: {7}</source>
        <translation>{0}：不一致：工作点处 {1:.2f} {2}（预期 {3:.2f}），{4:.3f} {5}（预期 {6:.3f}）；可疑：{7}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="118"/>
        <source>world</source>
        <extracomment>Height (px) of the word beside a node (&quot;world&quot;, &quot;unknown base&quot;). Half the height of a positioner&apos;s box (a robot&apos;s circle has radius NODE_R). Largest ratio of the robots&apos; ellipse&apos;s height to its width: a tall, narrow canvas (the Cell tab at 1920x1080, ~445x700 px) draws the graph centred at this ratio rather than stretched to the canvas. A wide canvas keeps its width: the edge labels are horizontal text and use it. Length unit of the residuals written on the edges (the session&apos;s).</extracomment>
        <translation>世界</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="118"/>
        <source>unknown base</source>
        <translation>基座未知</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="161"/>
        <source>measured</source>
        <translation>已测量</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="241"/>
        <source>No cell solved yet</source>
        <translation>工作站尚未求解</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="298"/>
        <source>The robot whose base is the world; changing it re-expresses every frame (no refit).
A robot whose base is not known yet can be chosen too: the cell is solved again.</source>
        <translation>以其基座为世界坐标系的机器人；更改后所有坐标系重新表达（不重新拟合）。
也可以选择基座尚未知的机器人：工作站会重新求解。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="307"/>
        <source>&amp;World:</source>
        <translation>世界(&amp;W)：</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="315"/>
        <source>Loop closures:</source>
        <translation>闭环检查：</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="337"/>
        <source>{0} (base unknown)</source>
        <translation>{0}（基座未知）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="352"/>
        <source>– no loop: the pairs form a tree (composed as in the paper)</source>
        <translation>– 无闭环：机器人对构成树（按论文方法串联）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="355"/>
        <source>{0} loop(s), {1} inconsistent.</source>
        <translation>{0} 个闭环，{1} 个不一致。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="357"/>
        <source>Unknown base: {0}.</source>
        <translation>基座未知：{0}。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/projections.py" line="32"/>
        <source>top</source>
        <translation>俯视</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/projections.py" line="32"/>
        <source>front</source>
        <translation>前视</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/projections.py" line="32"/>
        <source>side</source>
        <translation>侧视</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/gl_support.py" line="41"/>
        <source>OpenGL disabled (BASECAL_NO_GL=1): showing 2-D projections</source>
        <translation>OpenGL 已禁用（BASECAL_NO_GL=1）：显示二维投影</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/gl_support.py" line="44"/>
        <source>OpenGL unavailable ({0} platform): showing 2-D projections</source>
        <translation>OpenGL 不可用（{0} 平台）：显示二维投影</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/gl_support.py" line="64"/>
        <source>OpenGL unavailable (PyOpenGL: {0}): showing 2-D projections</source>
        <translation>OpenGL 不可用（PyOpenGL：{0}）：显示二维投影</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/gl_support.py" line="67"/>
        <source>OpenGL unavailable (no OpenGL context could be created): showing 2-D projections</source>
        <translation>OpenGL 不可用（无法创建 OpenGL 上下文）：显示二维投影</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/gl_support.py" line="73"/>
        <source>OpenGL unavailable (the OpenGL context cannot be made current): showing 2-D projections</source>
        <translation>OpenGL 不可用（无法激活 OpenGL 上下文）：显示二维投影</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/view3d.py" line="165"/>
        <source>touch labels: the first {0} drawn, {1} more hidden (too many to place)</source>
        <extracomment>More labelled touches than this and touch labels are left out unless asked for (they hide each other). Even with every touch labelled, at most this many touch labels are drawn (the rest are counted in the notes): placing them without overlap grows with their number, and thousands could never be read anyway. Scenes of sessions with more touches than this are built on a worker thread (see show_results). Pause (ms) between the projections of a scene drawn in steps: a real timer, so that timers already due (and input) run in between, not only the paint (a 0-ms one ran before them). Room around what is framed (the active positioner or pair): its box grows by this factor. Touch labels: None = only when there are few (see set_point_labels).</extracomment>
        <translation>触点标签：显示前 {0} 个，另有 {1} 个隐藏（太多无法放置）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/view3d.py" line="168"/>
        <source>touch labels hidden ({0} touches): View &gt; Label every touch</source>
        <translation>触碰点标签已隐藏（{0} 个触碰点）：视图 &gt; 标注每个触碰点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/view3d.py" line="403"/>
        <location filename="../../calib_gui/views/view3d.py" line="409"/>
        <source>labels left out where they would overlap: </source>
        <translation>因会重叠而省略的标签：</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="17"/>
        <source>positioner &apos;{0}&apos; is drawn in robot &apos;{1}&apos;&apos;s base: &apos;{1}&apos; is not placed in the world &apos;{2}&apos;</source>
        <extracomment>The templates of the notes (and label texts) the core&apos;s scene builder writes (:class:`core.note.Note`), listed so that the translation tools collect them; a test checks the list against the notes of the sample scenes.</extracomment>
        <translation>变位机“{0}”画在机器人“{1}”的基坐标中：“{1}”未放入世界坐标系“{2}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="18"/>
        <source>pair {0} is drawn in robot &apos;{1}&apos;&apos;s base: &apos;{1}&apos; is not placed in the world &apos;{2}&apos;</source>
        <translation>机器人对 {0} 画在机器人“{1}”的基坐标中：“{1}”未放入世界坐标系“{2}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="19"/>
        <source>positioner &apos;{0}&apos; is not solved: its touches are drawn unfitted</source>
        <translation>变位机“{0}”未求解：其触点按未拟合显示</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="20"/>
        <source>pair {0} is not solved: its touches are drawn unfitted</source>
        <translation>机器人对 {0} 未求解：其触点按未拟合显示</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="21"/>
        <source>uncertainty cones: half angle = {0:g} x the 1-sigma of each axis direction</source>
        <translation>不确定度锥：半角 = 各轴方向 1σ 的 {0:g} 倍</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="22"/>
        <source>robot &apos;{0}&apos; is not placed in the world: its base is not drawn</source>
        <translation>机器人“{0}”未放入世界坐标系：不显示其基坐标</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="23"/>
        <source>world=False: each positioner is drawn in its measuring robot&apos;s base, each pair in its master&apos;s base</source>
        <translation>world=False：每个变位机画在测量它的机器人基坐标中，每个机器人对画在其主机器人基坐标中</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="24"/>
        <source>violet target ({0}): {1}</source>
        <translation>紫色靶标（{0}）：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="27"/>
        <source>{0} (sigma {1}, cone x{2:g})</source>
        <translation>{0}（σ {1}，锥 x{2:g}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="75"/>
        <source>Frame: {0}&apos;s base</source>
        <translation>坐标系：{0} 的基座</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="75"/>
        <source>Frame: each robot&apos;s own base</source>
        <translation>坐标系：各机器人自己的基座</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="76"/>
        <source>Points: green = residual 0, red = {0:g} sigma or more; hollow grey = disabled</source>
        <translation>点：绿色 = 残差 0，红色 = {0:g}σ 或更大；空心灰色 = 已禁用</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="76"/>
        <source>New session</source>
        <extracomment>How long after a file read in the background appears its solve starts (ms): the window paints it first.</extracomment>
        <translation>新会话</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="90"/>
        <source>Opening {0}…</source>
        <translation>正在打开 {0}…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="94"/>
        <location filename="../../calib_gui/session/files.py" line="113"/>
        <source>Opened {0}</source>
        <translation>已打开 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="105"/>
        <source>{0}: cannot open: {1}</source>
        <translation>{0}：无法打开：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="136"/>
        <source>Saved {0}</source>
        <translation>已保存 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="152"/>
        <source>Import {0} points from {1}</source>
        <translation>从 {1} 导入 {0} 个点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="153"/>
        <source>Imported {0} touches from {1} into {2} / {3}</source>
        <translation>已从 {1} 导入 {0} 个触点到 {2} / {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="37"/>
        <source>4 angles over 90 deg (paper)</source>
        <translation>90 deg 内 4 个角度（论文）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="38"/>
        <source>6 over 150 / 300 deg</source>
        <translation>150 / 300 deg 内各 6 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="39"/>
        <source>paper P1..P4</source>
        <translation>论文 P1..P4</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="39"/>
        <source>cube corners</source>
        <translation>立方体角点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="66"/>
        <source>Plan touches</source>
        <translation>规划触碰点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="143"/>
        <source>Create the selected plan&apos;s rows in {0}&apos;s tables, with their joint values (one undo step),
and guide the touches one by one</source>
        <translation>在 {0} 的表格中按所选规划创建各行及其关节值（一步撤销），
并逐个引导触碰</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="145"/>
        <source>Add a positioner first: the plan&apos;s rows go in its tables</source>
        <translation>请先添加变位机：规划的各行放在其表格中</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="160"/>
        <source>This plan cannot be used: {0}</source>
        <translation>无法采用此规划：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="160"/>
        <source>select a plan first</source>
        <translation>请先选择一个规划</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="48"/>
        <source>Cell and touch noise</source>
        <translation>工作站与触碰噪声</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="51"/>
        <source>1-sigma of one touch (laser ~0.1 mm, by eye ~0.3 mm)</source>
        <translation>单次触碰的 1σ（激光约 0.1 mm，目测约 0.3 mm）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="52"/>
        <source>Touch sigma</source>
        <translation>触碰 σ</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="56"/>
        <location filename="../../calib_gui/panels/results.py" line="53"/>
        <location filename="../../calib_gui/panels/results.py" line="137"/>
        <source>Link length</source>
        <translation>连杆长度</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="58"/>
        <source>Feature radius ({0})</source>
        <translation>特征半径（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="60"/>
        <source>Geometry</source>
        <translation>几何</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="97"/>
        <location filename="../../calib_gui/panels/robot_training.py" line="49"/>
        <source>Positioner</source>
        <translation>变位机</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="71"/>
        <source>Plans (joint values in deg: -30,0,30,60 or -30..60:4; radius optional)</source>
        <translation>计划（关节值，单位度：-30,0,30,60 或 -30..60:4；半径可选）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="73"/>
        <source>{0} angles</source>
        <translation>{0} 角度</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="79"/>
        <source>Add plan</source>
        <translation>添加计划</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="80"/>
        <source>Remove plan</source>
        <translation>删除计划</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="81"/>
        <source>&amp;Use this plan</source>
        <translation>使用此计划(&amp;U)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="92"/>
        <source>Predicted 1-sigma (best in green)</source>
        <translation>预测的 1σ（最佳者为绿色）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="102"/>
        <source>Robot pairs</source>
        <translation>机器人对</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="109"/>
        <source>Point patterns both robots touch: paper, box, plane or line; size in mm</source>
        <translation>两台机器人都触碰的点型：paper、box、plane 或 line；尺寸单位 mm</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="73"/>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="110"/>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="60"/>
        <source>{0} as solved ({1} axes)</source>
        <translation>{0}，按求解结果（{1} 个轴）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="110"/>
        <source>Pattern</source>
        <translation>点型</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="110"/>
        <source>Size (mm)</source>
        <translation>尺寸 (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="114"/>
        <source>Sigma per pendant</source>
        <translation>每次示教器读数的 σ</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="182"/>
        <source>Plan touches — {0}</source>
        <translation>规划触碰点 — {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/recovery.py" line="21"/>
        <source>an unsaved session</source>
        <translation>一个未保存的会话</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/recovery.py" line="22"/>
        <source>Restore unsaved changes?</source>
        <translation>恢复未保存的更改吗？</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/recovery.py" line="23"/>
        <source>BaseCal did not close properly. Restore the unsaved changes to {0} (recovery copy of {1})?</source>
        <translation>BaseCal 上次未正常关闭。恢复对 {0} 的未保存更改吗（恢复副本时间 {1}）？</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/recovery.py" line="31"/>
        <source>Recovery copy unreadable: {0}</source>
        <translation>恢复副本无法读取：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/recovery.py" line="37"/>
        <source>Restored unsaved changes from {0}: save them to keep them</source>
        <translation>已恢复 {0} 的未保存更改：请保存以保留</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="42"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="108"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="178"/>
        <location filename="../../calib_gui/panels/diagnostics.py" line="48"/>
        <location filename="../../calib_gui/panels/diagnostics.py" line="51"/>
        <source>Label</source>
        <translation>标签</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="45"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="113"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="180"/>
        <source>Alignment</source>
        <translation>对准方式</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="45"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="113"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="180"/>
        <source>Enabled</source>
        <translation>启用</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="46"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="114"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="181"/>
        <location filename="../../calib_gui/panels/diagnostics.py" line="48"/>
        <source>Residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="79"/>
        <source>moves the {0} axis {1:.2f} {2} across and turns the axes up to {3:.3f} {4}</source>
        <translation>{0} 轴横向移动 {1:.2f} {2}，各轴最多转动 {3:.3f} {4}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="81"/>
        <source>moves the axes {0:.2f} {1} across and turns the axes up to {2:.3f} {3}</source>
        <translation>各轴横向移动 {0:.2f} {1}，最多转动 {2:.3f} {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="112"/>
        <source>{0} track</source>
        <translation>{0} 导轨</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="130"/>
        <source>P1</source>
        <translation>P1</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="143"/>
        <source>the slave</source>
        <translation>从机器人</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="144"/>
        <source>moves {0}&apos;s base {1:.2f} {2} (at the touch centroid) and turns it {3:.3f} {4}</source>
        <translation>{0} 的基座移动 {1:.2f} {2}（在触点质心处），转动 {3:.3f} {4}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="178"/>
        <source>Track</source>
        <translation>导轨位置</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="200"/>
        <source>moves the base at the track&apos;s far end {0:.2f} {1} and turns the travel {2:.4f} {3}</source>
        <translation>使导轨远端处的基座移动 {0:.2f} {1}，行程方向转动 {2:.4f} {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="96"/>
        <source>Alignment sensor</source>
        <extracomment>Sensor state (other than ready) -&gt; key of :data:`INDICATOR_LOOKS`.</extracomment>
        <translation>对准传感器</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/port_chooser.py" line="34"/>
        <source>Serial port, or a URL such as socket://host:port</source>
        <translation>串口，或 socket://host:port 这样的 URL</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/port_chooser.py" line="54"/>
        <source>Simulated</source>
        <translation>模拟</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/port_chooser.py" line="56"/>
        <source>Simulated LaserBuzz board (training mode)</source>
        <translation>模拟 LaserBuzz 传感板（训练模式）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/port_chooser.py" line="38"/>
        <source>Refresh the list of ports</source>
        <translation>刷新端口列表</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_dock.py" line="72"/>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_dock.py" line="74"/>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_dock.py" line="152"/>
        <source>Not connected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="548"/>
        <location filename="../../calib_gui/panels/device_dock.py" line="154"/>
        <source>{0} - {1}</source>
        <translation>{0} - {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment_parts.py" line="88"/>
        <source>Received light (LEVEL)</source>
        <extracomment>Number of alignment flashes shown (for tests and diagnostics).</extracomment>
        <translation>接收光强（LEVEL）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment_parts.py" line="94"/>
        <source>light: -</source>
        <translation>光强：-</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment_parts.py" line="97"/>
        <source>light: %p%</source>
        <translation>光强：%p%</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment_parts.py" line="104"/>
        <source>Training: jog the pin</source>
        <translation>训练：点动模拟针尖</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment_parts.py" line="120"/>
        <source>pin {0}, {1}, {2} mm - {3} mm off axis</source>
        <translation>针尖 {0}, {1}, {2} mm - 偏离轴线 {3} mm</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="119"/>
        <source>The touch row a laser confirmation (ALIGNED) is recorded into</source>
        <translation>激光确认（已对准）将记录到的触点行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="127"/>
        <source>Mute buzzer</source>
        <translation>关闭蜂鸣器</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="128"/>
        <source>Silence the board&apos;s buzzer (BUZ 0) and the app&apos;s sound</source>
        <translation>关闭板上蜂鸣器（BUZ 0）和程序的声音</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="191"/>
        <source>ALIGNED goes to: {0}</source>
        <translation>已对准时记录到：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="192"/>
        <source>ALIGNED goes to: no touch row selected</source>
        <translation>已对准时记录到：未选择触点行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="210"/>
        <source>(no port): {0}</source>
        <translation>（无端口）：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="252"/>
        <source>The board answered an error: {0}</source>
        <translation>传感板报告错误：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="282"/>
        <source>{0}: beam received - the pin is on the hole axis</source>
        <translation>{0}：收到光束 - 针尖位于孔轴线上</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="283"/>
        <source>{0}: beam interrupted - the pin is off the hole axis</source>
        <translation>{0}：光束被遮断 - 针尖偏离孔轴线</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="284"/>
        <source>No sensor connected; the rest of BaseCal works without one</source>
        <translation>未连接传感器；BaseCal 的其他功能无需传感器即可使用</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="285"/>
        <source>{0}: waiting for the board&apos;s HELLO</source>
        <translation>{0}：正在等待传感板的 HELLO</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="286"/>
        <source>{0}: no data from the board recently (checking)</source>
        <translation>{0}：传感板近期无数据（正在检查）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="35"/>
        <source>KUKA A,B,C (deg)</source>
        <extracomment>The rotation conventions&apos; names as the GUI shows them (the keys of :data:`core.geometry.poses.CONVENTIONS`).</extracomment>
        <translation>KUKA A,B,C (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="36"/>
        <source>FANUC W,P,R (deg)</source>
        <translation>FANUC W,P,R (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="37"/>
        <source>Yaskawa Rx,Ry,Rz (deg)</source>
        <translation>安川 Rx,Ry,Rz (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="38"/>
        <source>ABB quaternion q1..q4</source>
        <translation>ABB 四元数 q1..q4</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="39"/>
        <source>UR rotation vector (rad)</source>
        <translation>UR 旋转矢量 (rad)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="40"/>
        <source>3x3 matrix</source>
        <translation>3x3 矩阵</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="58"/>
        <source>Rotation convention for poses and copy buttons</source>
        <translation>位姿与复制按钮所用的旋转约定</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="135"/>
        <source>✖ error: {0}{1}</source>
        <translation>✖ 错误：{0}{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="221"/>
        <source>Copied to the clipboard ({0})</source>
        <translation>已复制到剪贴板（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="223"/>
        <source>Nothing to copy: not solved yet</source>
        <translation>无可复制内容：尚未求解</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="48"/>
        <source>Touch</source>
        <translation>触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="48"/>
        <source>Normalised</source>
        <translation>标准化残差</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="48"/>
        <source>Flag</source>
        <translation>标记</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="49"/>
        <source>LOO shift</source>
        <translation>留一平移</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="49"/>
        <source>LOO rotation</source>
        <translation>留一旋转</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="49"/>
        <source>Fit without it</source>
        <translation>去掉后的拟合</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="50"/>
        <source>Axis</source>
        <translation>轴</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="50"/>
        <source>Touches</source>
        <translation>触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="50"/>
        <source>Off fitted axis</source>
        <translation>偏离拟合轴</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="51"/>
        <source>Check</source>
        <translation>校验</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="51"/>
        <source>Measured</source>
        <translation>实测</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="51"/>
        <source>Predicted</source>
        <translation>预测</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="51"/>
        <source>Distance</source>
        <translation>距离</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="52"/>
        <source>Expected (RMS)</source>
        <translation>预期 (RMS)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="52"/>
        <source>Sigmas</source>
        <translation>σ 倍数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="126"/>
        <source>No diagnostics yet: solve the session first.</source>
        <translation>尚无诊断：请先求解会话。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="129"/>
        <source>Geometry warnings</source>
        <translation>几何警告</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="137"/>
        <source>Consistency with the touch sigma</source>
        <translation>与触碰 σ 的一致性</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="145"/>
        <source>Touches: residuals, outliers, leave-one-out</source>
        <translation>触碰点：残差、离群点、留一法</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="161"/>
        <source>The paper&apos;s 3-touch solutions (Tables I-III)</source>
        <translation>论文中的三点解（表 I–III）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="170"/>
        <source>Validation checks (not used in the fit)</source>
        <translation>验证检查（不参与拟合）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="243"/>
        <source>None: the touch geometry is sound.</source>
        <translation>无：触点几何良好。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="255"/>
        <source>{0}: chi-square {1:.2f} for {2} dof, p = {3:.3g}: {4}</source>
        <translation>{0}：卡方 {1:.2f}，自由度 {2}，p = {3:.3g}：{4}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="257"/>
        <source>; touches scatter like {0:.3f} {1} (touch_sigma {2:.3f} {1})</source>
        <translation>；触点离散相当于 {0:.3f} {1}（touch_sigma {2:.3f} {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="271"/>
        <source>normalised {0} sigma (chi-square {1}, {2} dof, p {3})</source>
        <translation>标准化残差 {0}σ（卡方 {1}，自由度 {2}，p {3}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="272"/>
        <source>; {0} sigma once the outliers are left out</source>
        <translation>；去掉离群点后为 {0}σ</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="274"/>
        <source> (approximate: equal leverage)</source>
        <translation>（近似：按等杠杆计算）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="278"/>
        <source>cannot solve: {0}</source>
        <translation>无法求解：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="280"/>
        <source>chi-square {0:.1f}, p {1:.2g}</source>
        <translation>卡方 {0:.1f}，p {1:.2g}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="289"/>
        <source>Not measured: {0}</source>
        <translation>未测定：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="295"/>
        <source>Outliers: {0} — disable them or touch them again.</source>
        <translation>离群点：{0} — 请禁用或重新触碰。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="296"/>
        <location filename="../../calib_gui/panels/diagnostics.py" line="299"/>
        <source>{0} ({1} sigma)</source>
        <translation>{0}（{1}σ）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="298"/>
        <source>Suspect: {0} (the fit is still consistent; about 1 touch in 370 is this far by chance).</source>
        <translation>可疑：{0}（拟合仍一致；约每 370 个触点中有 1 个会偶然偏离这么远）。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="302"/>
        <source>No outliers.</source>
        <translation>无离群点。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="308"/>
        <source>{0}: leaving out {1} moves the result most ({2} {3}, {4} {5}).</source>
        <translation>{0}：去掉 {1} 对结果影响最大（{2} {3}，{4} {5}）。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="326"/>
        <source>spread of {0}&apos;s solutions: {1} {2}</source>
        <translation>{0} 各解的离散：{1} {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="335"/>
        <source>{0} first link length per solution pair: {1}; average {2} {3}</source>
        <translation>{0} 各解对的第一连杆长度：{1}；平均 {2} {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="338"/>
        <source> (nominal {0:g})</source>
        <translation>（名义值 {0:g}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="352"/>
        <source>predicted from {0}</source>
        <translation>由 {0} 预测</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="352"/>
        <source>predicted from the fitted model</source>
        <translation>由拟合模型预测</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="73"/>
        <source>Record: read from the controller ({0})</source>
        <extracomment>Complete, enabled touches at different joint values an axis needs before it can be fitted. Shortcuts of the panel&apos;s buttons (the positioner tab installs them). The last line&apos;s colours: what is missing (amber), and touches that do not agree (the verdict&apos;s red).</extracomment>
        <translation>记录：从控制器读取（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="74"/>
        <source>; type the {0}</source>
        <translation>；请输入{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="76"/>
        <source>Record: laser-confirmed — align on the laser, then type or read X Y Z</source>
        <translation>记录：激光确认 — 先按激光对准，再输入或读取 X Y Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="77"/>
        <source>Record: type X Y Z from the pendant (visual alignment)</source>
        <translation>记录：从示教器抄录 X Y Z（目视对准）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="84"/>
        <source>  ✔ recorded</source>
        <translation>  ✔ 已记录</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="53"/>
        <location filename="../../calib_gui/models/editing.py" line="69"/>
        <location filename="../../calib_gui/panels/guide.py" line="85"/>
        <location filename="../../calib_gui/session/alignment.py" line="122"/>
        <location filename="../../calib_gui/session/document.py" line="107"/>
        <location filename="../../calib_gui/session/document.py" line="112"/>
        <location filename="../../calib_gui/session/document.py" line="118"/>
        <location filename="../../calib_gui/session/recording.py" line="171"/>
        <source>row {0}</source>
        <translation>第 {0} 行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="55"/>
        <source>Enable {0}</source>
        <translation>启用 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="55"/>
        <source>Disable {0}</source>
        <translation>禁用 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="63"/>
        <location filename="../../calib_gui/views/point_table.py" line="81"/>
        <source>{0}, row {1}: {2}</source>
        <extracomment>Rows (the first and last halves) whose values set the number columns&apos; widths. Qt&apos;s header measures this many sections at each end for its size hint (each asking the model ~9 roles). Style of an editor holding a value the cell refuses.</extracomment>
        <translation>{0}，第 {1} 行：{2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="69"/>
        <source>Edit {0} of {1}</source>
        <translation>编辑 {1} 的 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="90"/>
        <source>Took X Y Z from the pose; {0}</source>
        <translation>已从位姿取 X Y Z；{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="90"/>
        <source>Took X Y Z from the pose</source>
        <translation>已从位姿取 X Y Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="125"/>
        <source>Add {0} rows</source>
        <translation>添加 {0} 行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="131"/>
        <location filename="../../calib_gui/models/editing.py" line="137"/>
        <source>Remove row</source>
        <translation>删除行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="131"/>
        <location filename="../../calib_gui/models/editing.py" line="137"/>
        <source>Remove {0} rows</source>
        <translation>删除 {0} 行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="160"/>
        <source>Clear {0} cells</source>
        <translation>清除 {0} 个单元格</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="160"/>
        <source>Clear 1 cell</source>
        <translation>清除 1 个单元格</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="86"/>
        <source>Touch {0} of {1}: axis {2}, {3}</source>
        <translation>触点 {0} / {1}：轴 {2}，{3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="89"/>
        <source>Drive {0} to {1} {2}</source>
        <translation>将 {0} 转到 {1} {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="91"/>
        <source> (keep {0})</source>
        <translation>（保持 {0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="93"/>
        <source>Touch feature {0}</source>
        <translation>触碰特征 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="95"/>
        <source>Touch the same feature as the other {0} touches</source>
        <translation>触碰与 {0} 其他触点相同的特征</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="107"/>
        <source>{0} needs {1} more touches</source>
        <translation>{0} 还需要 {1} 个触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="107"/>
        <source>{0} needs {1} more touch</source>
        <translation>{0} 还需要 {1} 个触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="115"/>
        <source>For a result: {0}</source>
        <translation>要得到结果：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="116"/>
        <source>Enough touches for a result; every further touch makes it more certain</source>
        <translation>触点已足够得到结果；每多一个触点结果更可靠</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="121"/>
        <source>A typo in one {0} touch would be found but not named: one more {0} touch at {1} names it</source>
        <translation>某个 {0} 触点中的输入错误能被发现但无法确定是哪一个：在 {1} 处再触碰一次 {0} 即可确定</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="131"/>
        <source>{0} does not fit the other touches: check what was typed, or touch it again</source>
        <translation>{0} 与其他触点不一致：请检查输入的数值，或重新触碰</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="133"/>
        <source>One of {0} does not fit the other touches: check what was typed, or touch them again</source>
        <translation>{0} 之一与其他触点不一致：请检查输入的数值，或重新触碰</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="134"/>
        <source> or </source>
        <translation> 或 </translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="135"/>
        <source>The touches do not agree with each other (see Diagnostics): more than one may be off</source>
        <translation>触点之间不一致（见诊断）：可能不止一个有误</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="178"/>
        <source>◀ Back ({0})</source>
        <translation>◀ 上一个（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="179"/>
        <source>Skip ▶ ({0})</source>
        <translation>跳过 ▶（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="180"/>
        <source>End guided mode</source>
        <translation>结束引导模式</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="186"/>
        <source>Go to the previous touch of the plan</source>
        <translation>转到计划中的上一个触碰点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="187"/>
        <source>Leave this touch for later and go to the next one</source>
        <translation>稍后再做此触碰点，转到下一个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="215"/>
        <source>Guided mode: no touches planned yet</source>
        <translation>引导模式：尚未规划触碰点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="216"/>
        <source>Plan touches… → Use this plan creates the rows</source>
        <translation>规划触碰点… → “使用此计划”会创建表格行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="223"/>
        <source>  ⚠ does not fit the others</source>
        <translation>  ⚠ 与其他触点不一致</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="227"/>
        <source>All {0} touches recorded. </source>
        <translation>全部 {0} 个触点已记录。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="228"/>
        <source>{0} of {1} recorded. </source>
        <translation>已记录 {0} / {1}。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="231"/>
        <source>One more {0} touch at {1} would tell which</source>
        <translation>在 {1} 处再触碰一次 {0} 即可确定是哪一个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="233"/>
        <source>{0}. {1}</source>
        <translation>{0}。{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="238"/>
        <location filename="../../calib_gui/panels/verdict.py" line="68"/>
        <source>Add a {0} touch at {1}</source>
        <translation>在 {1} 处添加一个 {0} 触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="29"/>
        <source>least squares</source>
        <extracomment>How a pair&apos;s method is shown (session key -&gt; text marked for translation, shown with tr()).</extracomment>
        <translation>最小二乘</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="29"/>
        <source>paper</source>
        <translation>论文方法</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="58"/>
        <source>Rotation sigma</source>
        <translation>旋转 σ</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="58"/>
        <source>Translation sigma</source>
        <translation>平移 σ</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="69"/>
        <source>Track travel</source>
        <translation>导轨行程</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="73"/>
        <source>Copy pose</source>
        <translation>复制位姿</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="73"/>
        <source>X, Y, Z and rotation in the chosen convention</source>
        <translation>X、Y、Z 及所选约定下的旋转</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="74"/>
        <source>The transform as 4 tab-separated lines</source>
        <translation>该变换，4 行，以制表符分隔</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="93"/>
        <source>No robot pair: add one with &apos;Add pair&apos;</source>
        <translation>没有机器人对：请用“添加机器人对”添加</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="97"/>
        <location filename="../../calib_gui/panels/results.py" line="243"/>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="105"/>
        <source>{0}&apos;s base at track zero in {1}&apos;s base (p_{1} = T p_{0}), {2}</source>
        <translation>{0} 在导轨零点的基座在 {1} 基座中（p_{1} = T p_{0}），{2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="108"/>
        <source>{0}&apos;s base in {1}&apos;s base (p_{1} = T p_{0}), {2}</source>
        <translation>{0} 的基座在 {1} 基座中（p_{1} = T p_{0}），{2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="113"/>
        <source>direction ({0}) in {1}&apos;s base, {2} {3} {4}; scale {5} {2} {6} {7}/{7}</source>
        <translation>方向（{0}，{1} 基座中）{2} {3} {4}；比例 {5} {2} {6} {7}/{7}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="119"/>
        <source>— (not solved)</source>
        <translation>—（未求解）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="134"/>
        <source>{0} (at the touch centroid)</source>
        <translation>{0}（在触碰点质心处）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="53"/>
        <location filename="../../calib_gui/panels/results.py" line="137"/>
        <source>Axis angle</source>
        <translation>轴夹角</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="54"/>
        <location filename="../../calib_gui/panels/results.py" line="138"/>
        <source>Common normal</source>
        <translation>公垂线</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/nominal.py" line="23"/>
        <location filename="../../calib_gui/panels/results.py" line="208"/>
        <source>Nominal</source>
        <extracomment>The actual values are in &quot;Link geometry&quot; just above (and in each deviation&apos;s tooltip).</extracomment>
        <translation>名义值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/nominal.py" line="23"/>
        <location filename="../../calib_gui/panels/results.py" line="196"/>
        <source>Tolerance</source>
        <translation>公差</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/nominal.py" line="23"/>
        <source>Deviation</source>
        <translation>偏差</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/nominal.py" line="23"/>
        <source>Result</source>
        <translation>结论</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="50"/>
        <location filename="../../calib_gui/panels/results.py" line="119"/>
        <source>Origin</source>
        <translation>原点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="119"/>
        <source>Origin sigma</source>
        <translation>原点 σ</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="119"/>
        <source>Direction</source>
        <translation>方向</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="50"/>
        <location filename="../../calib_gui/panels/results.py" line="120"/>
        <source>Radius</source>
        <translation>半径</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="59"/>
        <location filename="../../calib_gui/panels/results.py" line="120"/>
        <source>Residual RMS / max</source>
        <translation>残差 RMS / 最大值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="120"/>
        <source>Touches used</source>
        <translation>使用的触碰点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="134"/>
        <source>Link geometry</source>
        <extracomment>per axis: {row key: value label}</extracomment>
        <translation>连杆几何</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="59"/>
        <location filename="../../calib_gui/panels/results.py" line="138"/>
        <source>chi² / dof</source>
        <translation>χ² / 自由度</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="144"/>
        <source>Deviation from nominal</source>
        <translation>与名义值的偏差</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="146"/>
        <source>Nominals and tolerances are saved in the session; the export gives the same verdict. No tolerance: |deviation| ≤ 3σ.</source>
        <translation>名义值与公差保存在会话中；导出给出相同的判定。无公差时：|偏差| ≤ 3σ。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="158"/>
        <location filename="../../calib_gui/core_notes.py" line="459"/>
        <location filename="../../calib_gui/core_notes.py" line="536"/>
        <location filename="../../calib_gui/panels/results.py" line="160"/>
        <source>none</source>
        <extracomment>PASS / FAIL / &quot;&quot; per quantity, as shown (for tests and reports).</extracomment>
        <translation>无</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="161"/>
        <source>Nominal {0} from the drawing; empty for none</source>
        <translation>图纸上的名义{0}；留空表示无</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="165"/>
        <source>3 sigma</source>
        <translation>3σ</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="166"/>
        <source>Allowed |deviation| of the {0} (saved in the session);
empty: the rule is |deviation| &lt;= 3 sigma</source>
        <translation>{0}允许的 |偏差|（保存在会话中）；
留空：规则为 |偏差| &lt;= 3σ</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="172"/>
        <source>Copy axes</source>
        <translation>复制轴</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="172"/>
        <source>Axis origins, directions and frames (in the chosen convention)</source>
        <translation>轴的原点、方向和坐标系（所选约定）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="173"/>
        <source>Copy link geometry</source>
        <translation>复制连杆几何</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="173"/>
        <source>Link length, axis angle and common normal with sigma</source>
        <translation>连杆长度、轴夹角和公垂线，含 σ</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="200"/>
        <source>Tolerance {0}: must be a positive number (empty for the 3-sigma rule), got {1}</source>
        <translation>公差 {0}：必须为正数（留空则按 3σ 规则），输入为 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="232"/>
        <source> ({0} left out of the fit)</source>
        <translation>（{0} 已排除在拟合之外）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="240"/>
        <source>No positioner: add one with &apos;Add positioner&apos;</source>
        <translation>没有变位机：请用“添加变位机”添加</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="249"/>
        <source>{0}: axes in {1}&apos;s base ({2} fit)</source>
        <translation>{0}：{1} 基座中的轴（{2} 拟合）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="252"/>
        <source>Axis {0}: {1}</source>
        <translation>轴 {0}：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="261"/>
        <source>{0} {1} across / {2} along {3}</source>
        <translation>{0} 横向 {1} / 沿轴 {2} {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="230"/>
        <source>{0} of {1}</source>
        <translation>{0} / {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="275"/>
        <source>— (needs two solved axes)</source>
        <translation>—（需要两个已求解的轴）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="286"/>
        <source>Centre of the first feature&apos;s circle, on the axis line</source>
        <translation>第一个特征圆的圆心，位于轴线上</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="287"/>
        <source>1-sigma of the origin across the axis (what matters) / along it</source>
        <translation>原点的 1σ：垂直于轴（关键）/ 沿轴</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="288"/>
        <source>Axis frame in the chosen convention: Z along the axis, X toward the feature at zero</source>
        <translation>按所选姿态约定的轴坐标系：Z 沿轴线，X 指向零位时的特征</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="333"/>
        <source>actual {0}, nominal {1:g} {2}: |deviation| {3:.3f} {2}; rule: {4}</source>
        <translation>实际 {0}，名义 {1:g} {2}：|偏差| {3:.3f} {2}；判定规则：{4}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="337"/>
        <source>— no rule</source>
        <translation>— 无判定规则</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="337"/>
        <source>No sigma for this quantity: give a tolerance</source>
        <translation>该量没有 σ：请给出公差</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="341"/>
        <source>✔ PASS (≤ {0})</source>
        <translation>✔ 合格（≤ {0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="341"/>
        <source>✖ FAIL (&gt; {0})</source>
        <translation>✖ 不合格（&gt; {0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="58"/>
        <source>&apos;plate&apos;: the point in the positioner&apos;s TCP frame; a robot: as read in its base at home</source>
        <translation>“plate”：该点在变位机 TCP 坐标系中；机器人：在原位时于其基座中读取的坐标</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="68"/>
        <source>Positioner:</source>
        <translation>变位机：</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="69"/>
        <source>Joints:</source>
        <translation>关节：</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="70"/>
        <source>Point (X Y Z):</source>
        <translation>点（X Y Z）：</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="71"/>
        <source>Point given in:</source>
        <translation>点所在坐标系：</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="73"/>
        <location filename="../../calib_gui/panels/where.py" line="85"/>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="73"/>
        <location filename="../../calib_gui/panels/where.py" line="85"/>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="73"/>
        <location filename="../../calib_gui/panels/where.py" line="85"/>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="81"/>
        <source>Track values:</source>
        <translation>导轨位置：</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="85"/>
        <source>1-sigma</source>
        <translation>1σ</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="86"/>
        <source>Origin of each robot&apos;s base in the world at its track value; its 1-sigma includes the track&apos;s travel, growing away from track zero</source>
        <translation>各机器人基坐标原点在世界坐标系中（按其导轨位置）；1σ 包含导轨行程的不确定度，离导轨零点越远越大</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="92"/>
        <source>Bases on tracks (origin in the world):</source>
        <translation>导轨上的基坐标（世界坐标系中的原点）：</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="121"/>
        <source>plate</source>
        <translation>工作台</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="149"/>
        <source>track value of robot {0} (calibrated from {1:g} to {2:g} {3})</source>
        <translation>机器人 {0} 的导轨位置（标定范围 {1:g} 至 {2:g} {3}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="151"/>
        <source>track value of robot {0}</source>
        <translation>机器人 {0} 的导轨位置</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="228"/>
        <source>joint {0} ({1})</source>
        <translation>关节 {0}（{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="254"/>
        <source>No positioner in this session.</source>
        <translation>本会话中没有变位机。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="270"/>
        <location filename="../../calib_gui/views/drawing.py" line="26"/>
        <source>{0} (world)</source>
        <translation>{0}（世界）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="273"/>
        <source>Kinematics of {0} as measured by {1}; {2} in each robot&apos;s base</source>
        <translation>{0} 的运动学（由 {1} 测得）；各机器人基坐标中，单位 {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="275"/>
        <source>{0} at track {1} {2}</source>
        <translation>{0} 位于导轨 {1} {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="278"/>
        <source> With {0}&apos;s measurement: {1} {2} away.</source>
        <translation> 按 {0} 的测量：相差 {1} {2}。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="38"/>
        <source>&amp;Guided mode</source>
        <translation>引导模式(&amp;G)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="41"/>
        <source>Show the next touch to make, in large type ({0}: skip, {1}: back)</source>
        <translation>以大字显示下一个要做的触碰点（{0}：跳过，{1}：返回）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="82"/>
        <source>Plan not used: {0}</source>
        <extracomment>The touch the guided mode is on: (axis, row).</extracomment>
        <translation>未采用规划：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="85"/>
        <source>Use plan &apos;{0}&apos;</source>
        <translation>使用规划“{0}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="91"/>
        <source>remove empty rows</source>
        <translation>删除空行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="95"/>
        <source>add the plan&apos;s rows</source>
        <translation>添加规划的行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="100"/>
        <source>Plan &apos;{0}&apos;: {1} touches to make; the panel above the tables says which</source>
        <translation>规划“{0}”：需触碰 {1} 次；表格上方的面板会提示每一步</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="204"/>
        <source>add a {0} touch</source>
        <translation>添加一个 {0} 触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="206"/>
        <source>{0}: one more touch at {1}; the panel above the tables says where</source>
        <translation>{0}：在 {1} 处再触碰一次；表格上方的面板会说明位置</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="207"/>
        <source>{0}: one more touch at {1}: touch it and type X Y Z</source>
        <translation>{0}：在 {1} 再触碰一次：触碰后输入 X Y Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="73"/>
        <source>Add &amp;robot</source>
        <extracomment>The narrowest the results column beside a pair table may be (its pose table, X..C, is ~360 px). Called before focusing a widget of this tab (the window makes the tab current).</extracomment>
        <translation>添加机器人(&amp;R)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="76"/>
        <source>Remove robot</source>
        <translation>删除机器人</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="78"/>
        <source>Add p&amp;air</source>
        <translation>添加机器人对(&amp;A)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="81"/>
        <source>Remove pair</source>
        <translation>删除机器人对</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="84"/>
        <source>Robots</source>
        <translation>机器人</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="90"/>
        <source>Type or F2 to rename a robot; its pairs and positioners follow</source>
        <translation>直接输入或按 F2 重命名机器人；其机器人对和变位机随之更新</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="108"/>
        <source>least squares: rigid fit on all touches (default);
paper: circle P1..P3 + direction P4</source>
        <translation>least squares：对全部触碰点做刚体拟合（默认）；
paper：圆 P1..P3 + 方向 P4</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="109"/>
        <source>on a trac&amp;k</source>
        <translation>在导轨上(&amp;K)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="111"/>
        <source>The slave rides a track (a linear 7th axis): each touch records the track value
its pendant shows, and the fit finds the track&apos;s direction with the base</source>
        <translation>从机器人在导轨上（直线第 7 轴）：每个触点记录示教器显示的导轨位置，
拟合同时求出导轨方向和基坐标</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="118"/>
        <source>Mas&amp;ter</source>
        <translation>主机器人(&amp;T)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="119"/>
        <source>S&amp;lave</source>
        <translation>从机器人(&amp;L)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="123"/>
        <source>Met&amp;hod</source>
        <translation>方法(&amp;H)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="129"/>
        <source>No robot pair yet. Add a second robot, then &apos;Add pair&apos; (Ctrl+Shift+A).</source>
        <translation>还没有机器人对。请添加第二台机器人，然后“添加机器人对”（Ctrl+Shift+A）。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="154"/>
        <location filename="../../calib_gui/tabs/positioner.py" line="146"/>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="270"/>
        <source>add a point</source>
        <translation>添加一个点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="275"/>
        <source>{0}: touch it near ({1}) in {2}&apos;s base and type both pendants&apos; readings</source>
        <translation>{0}：在 {2} 基座坐标系中 ({1}) 附近触碰，并输入两台示教器的读数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/track_box.py" line="45"/>
        <source>The robot on the track touches one fixed point with the track at several values;
the fit finds the track&apos;s direction from them (with the pair touches that record a track value)</source>
        <extracomment>One table per session track (``tracks[k]``), in :attr:`tabs`.</extracomment>
        <translation>导轨上的机器人在多个导轨位置触碰同一固定点；
拟合由这些触碰点（以及记录了导轨位置的机器人对触碰点）求出导轨方向</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/track_box.py" line="50"/>
        <source>Add track touch</source>
        <translation>添加导轨触碰点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/track_box.py" line="52"/>
        <source>Remove track touch</source>
        <translation>删除导轨触碰点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/track_box.py" line="126"/>
        <source>Track of {0}: touches of one fixed point at several track values</source>
        <translation>{0} 的导轨：在多个导轨位置触碰同一固定点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/track_box.py" line="111"/>
        <source>Track of {0}</source>
        <translation>{0} 的导轨</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/common.py" line="93"/>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="156"/>
        <location filename="../../calib_gui/tabs/positioner.py" line="148"/>
        <source>Diagnostics</source>
        <translation>诊断</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/common.py" line="161"/>
        <source>Nothing to diagnose here yet.</source>
        <translation>这里还没有可诊断的内容。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/common.py" line="163"/>
        <source>Diagnosing…</source>
        <translation>诊断中…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/common.py" line="163"/>
        <source>No diagnostics: this part is not solved (see Results).</source>
        <translation>无诊断：这部分尚未求解（见“结果”）。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="75"/>
        <source>Add &amp;positioner</source>
        <extracomment>The results column keeps at least this width when the touch tables take what they need. Called before focusing a widget of this tab (the window makes the tab current).</extracomment>
        <translation>添加变位机(&amp;P)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="78"/>
        <source>Remove positioner</source>
        <translation>删除变位机</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="80"/>
        <source>Add a&amp;xis</source>
        <translation>添加轴(&amp;X)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="83"/>
        <source>Plan &amp;touches…</source>
        <translation>规划触碰点(&amp;T)…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="84"/>
        <source>Predict and compare the uncertainty of touch plans for this positioner</source>
        <translation>预测并比较此变位机各触碰计划的不确定度</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="58"/>
        <source>known angles</source>
        <extracomment>How a positioner fit is shown (session key -&gt; text marked for translation, shown with tr()).</extracomment>
        <translation>已知角度</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="58"/>
        <source>circle</source>
        <translation>圆</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="105"/>
        <source>known angles: maximum-likelihood fit using the joint values (default);
circle: plane + circle per axis, as in the paper</source>
        <extracomment>The plan dialog last opened (non-modal), if still open.</extracomment>
        <translation>known angles：利用关节值的最大似然拟合（默认）；
circle：每轴平面 + 圆拟合，与论文相同</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="108"/>
        <source>The positioner whose axes are shown below (a cell can have several; Ctrl+Shift+P adds one)</source>
        <translation>下方显示其轴的变位机（一个工作站可有多个；Ctrl+Shift+P 添加）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="109"/>
        <source>The positioner&apos;s name: used in results, exports and controller files</source>
        <translation>变位机名称：用于结果、导出和控制器文件</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="110"/>
        <source>The robot whose TCP touched this positioner&apos;s features: its base frame is the
frame the touches&apos; X Y Z are in</source>
        <translation>用 TCP 触碰此变位机特征的机器人：触碰点的 X Y Z
位于该机器人的基坐标系中</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="114"/>
        <source>Posi&amp;tioner</source>
        <translation>变位机(&amp;T)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="115"/>
        <source>&amp;Name</source>
        <translation>名称(&amp;N)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="119"/>
        <source>&amp;Measured by</source>
        <translation>测量机器人(&amp;M)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="120"/>
        <source>F&amp;it</source>
        <translation>拟合(&amp;I)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="128"/>
        <source>No positioner yet. Add one with &apos;Add positioner&apos; (Ctrl+Shift+P).</source>
        <translation>还没有变位机。请用“添加变位机”（Ctrl+Shift+P）添加。</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="317"/>
        <source>Axis {0}  (Alt+{0}: its table)</source>
        <translation>轴 {0}（Alt+{0}：跳到其表格）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="322"/>
        <source>Name of axis {0} (its joint column in both tables); axes go in kinematic order, ground first,
e.g. tilt, then turn</source>
        <translation>轴 {0} 的名称（即两个表格中的关节列名）；轴按运动链顺序排列，从地面开始，
例如先 tilt 后 turn</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="326"/>
        <source>Remove axis</source>
        <translation>删除轴</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="329"/>
        <source>Axis {0} name</source>
        <translation>轴 {0} 名称</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="125"/>
        <location filename="../../calib_gui/views/point_table.py" line="187"/>
        <source>Add row</source>
        <extracomment>The column a new row starts in once a key is typed (Enter on the last row), else None.</extracomment>
        <translation>添加行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/point_table.py" line="188"/>
        <source>Remove rows</source>
        <translation>删除行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/point_table.py" line="189"/>
        <source>Paste</source>
        <translation>粘贴</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/point_table.py" line="190"/>
        <source>Copy</source>
        <translation>复制</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/point_table.py" line="302"/>
        <source>The last row is still empty: type its values first</source>
        <translation>最后一行仍为空：请先输入其数值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/point_table.py" line="306"/>
        <source>End of the table: type to start a new row</source>
        <translation>已到表格末尾：输入即开始新行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="41"/>
        <source>Invalid robot address</source>
        <extracomment>Robot error class -&gt; heading (the most specific class in the error&apos;s MRO wins).</extracomment>
        <translation>机器人地址无效</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="42"/>
        <source>The controller&apos;s client library is not installed</source>
        <translation>未安装该控制器的客户端库</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="43"/>
        <source>Cannot reach the controller</source>
        <translation>无法连接到控制器</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="44"/>
        <source>Connection to the controller lost</source>
        <translation>与控制器的连接已断开</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="45"/>
        <source>The controller stopped answering</source>
        <translation>控制器已停止响应</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="46"/>
        <source>No fresh reading from the controller</source>
        <translation>控制器没有新的读数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="47"/>
        <source>The controller&apos;s answer cannot be understood</source>
        <translation>无法识别控制器的应答</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="48"/>
        <location filename="../../calib_gui/panels/device_texts.py" line="49"/>
        <source>Robot controller fault</source>
        <translation>机器人控制器故障</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="53"/>
        <source>Cannot open the port</source>
        <extracomment>Sensor error class -&gt; heading; a ValueError is the factory refusing the port or URL.</extracomment>
        <translation>无法打开端口</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="54"/>
        <source>No greeting from the board</source>
        <translation>传感板没有应答握手</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="55"/>
        <source>Not a supported LaserBuzz board</source>
        <translation>不是受支持的 LaserBuzz 传感板</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="56"/>
        <source>Sensor lost</source>
        <translation>传感器已断开</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="57"/>
        <source>The sensor stopped answering</source>
        <translation>传感器已停止响应</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="58"/>
        <location filename="../../calib_gui/panels/device_texts.py" line="60"/>
        <source>Sensor fault</source>
        <translation>传感器故障</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="59"/>
        <source>Invalid port or URL</source>
        <translation>端口或 URL 无效</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="64"/>
        <source>disconnected</source>
        <extracomment>State value (robot and sensor) -&gt; its word in the status line.</extracomment>
        <translation>未连接</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="65"/>
        <source>connecting</source>
        <translation>正在连接</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="66"/>
        <source>connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="67"/>
        <source>ready</source>
        <translation>就绪</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="68"/>
        <source>no fresh data</source>
        <translation>无新数据</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="69"/>
        <source>fault</source>
        <translation>故障</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="25"/>
        <source>✔ ALIGNED</source>
        <extracomment>Laser sensor looks.</extracomment>
        <translation>✔ 已对准</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="26"/>
        <source>✖ NOT ALIGNED</source>
        <translation>✖ 未对准</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="27"/>
        <source>– NO DEVICE</source>
        <translation>– 无设备</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="28"/>
        <location filename="../../calib_gui/panels/indicator.py" line="36"/>
        <source>… CONNECTING</source>
        <translation>… 正在连接</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="29"/>
        <location filename="../../calib_gui/panels/indicator.py" line="37"/>
        <source>⏸ NO DATA</source>
        <translation>⏸ 无数据</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="30"/>
        <location filename="../../calib_gui/panels/indicator.py" line="38"/>
        <source>⚠ FAULT</source>
        <translation>⚠ 故障</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="34"/>
        <source>✔ CONNECTED</source>
        <extracomment>Robot controller looks (same colours for the same meaning).</extracomment>
        <translation>✔ 已连接</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="35"/>
        <source>– NOT CONNECTED</source>
        <translation>– 未连接</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/jog_pad.py" line="31"/>
        <source>Jog step</source>
        <translation>点动步长</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/jog_pad.py" line="32"/>
        <source>Step</source>
        <translation>步长</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="86"/>
        <location filename="../../calib_gui/robot_wiring.py" line="66"/>
        <source>Robot</source>
        <extracomment>Seconds a Record waits for a reading taken after the key press. Robot state -&gt; key of :data:`ROBOT_LOOKS`.</extracomment>
        <translation>机器人</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="112"/>
        <source>Record touch (F9)</source>
        <translation>记录触点（F9）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="114"/>
        <source>Read the TCP and the positioner&apos;s joints from the controller into the selected row, then go to the next row (one undo step)</source>
        <translation>从控制器读取 TCP 和变位机关节值到所选行，然后转到下一行（一步撤销）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="118"/>
        <source>Auto-record on ALIGNED</source>
        <translation>已对准时自动记录</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="120"/>
        <source>Record the touch whenever the laser sensor reports ALIGNED</source>
        <translation>激光传感器每次报告已对准时记录触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="187"/>
        <source>Record goes to: {0}</source>
        <translation>记录到：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="188"/>
        <source>Record goes to: no touch row selected</source>
        <translation>记录到：未选择触点行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="198"/>
        <source>(no address): {0}</source>
        <translation>（无地址）：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="237"/>
        <source>not connected: press Connect in the Robot dock first</source>
        <translation>未连接：请先在机器人面板中点击“连接”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="277"/>
        <source>{0}: reading the controller</source>
        <translation>{0}：正在读取控制器</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="278"/>
        <source>No robot connected; type the touches, or choose a driver and Connect</source>
        <translation>未连接机器人；请手动输入触点，或选择驱动后点击“连接”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="279"/>
        <source>{0}: connecting</source>
        <translation>{0}：正在连接</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="280"/>
        <source>{0}: no fresh reading for a while (controller silent?)</source>
        <translation>{0}：较长时间没有新读数（控制器无响应？）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="287"/>
        <source>TCP {0}, {1}, {2} mm</source>
        <translation>TCP {0}, {1}, {2} mm</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="19"/>
        <source>Simulated cell (training)</source>
        <extracomment>(label, scheme, default address, default external axes giving the positioner joints); labels are shown through tr() (product and protocol names stay as they are in every language)</extracomment>
        <translation>模拟工作站（训练）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="46"/>
        <source>&amp;Driver</source>
        <translation>驱动(&amp;D)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="49"/>
        <source>Host name or IP address (options after &apos;?&apos;, see docs/robot-connections.md), or a full URL such as kuka://10.0.0.5:7000</source>
        <translation>主机名或 IP 地址（“?”后为选项，见 docs/robot-connections.md），或完整 URL，如 kuka://10.0.0.5:7000</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="51"/>
        <source>&amp;Address</source>
        <translation>地址(&amp;A)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="54"/>
        <source>The controller&apos;s external axes giving the positioner&apos;s joints, in axis order (e.g. E1, E2); empty: type the joint values</source>
        <translation>给出变位机关节值的控制器外部轴，按轴顺序（如 E1, E2）；留空：手动输入关节值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="56"/>
        <source>&amp;External axes</source>
        <translation>外部轴(&amp;E)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="59"/>
        <source>The controller&apos;s external axis giving the track position of a robot on a track (e.g. E1 on a KUKA KL track, eax_a on an ABB IRBT); empty: type the track values</source>
        <translation>给出导轨上机器人导轨位置的控制器外部轴（例如 KUKA KL 导轨的 E1、ABB IRBT 的 eax_a）；留空：手动输入导轨位置</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="61"/>
        <source>Track axis</source>
        <translation>导轨轴</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="30"/>
        <source>Training: simulated cell</source>
        <extracomment>The simulated positioner&apos;s joints (names as in the cell&apos;s session) and their controller axes.</extracomment>
        <translation>训练：模拟工作站</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="43"/>
        <source> deg</source>
        <translation> °</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="45"/>
        <source>Positioner joint {0} (external axis {1})</source>
        <translation>变位机关节 {0}（外部轴 {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="53"/>
        <source>Approach</source>
        <translation>接近</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="55"/>
        <source>Move the robot near the feature (a fraction of a mm off its hole axis)</source>
        <translation>把机器人移到特征附近（偏离孔轴线不到 1 mm）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="59"/>
        <source>Feature</source>
        <translation>特征</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="60"/>
        <source>Jog (robot base frame)</source>
        <translation>点动（机器人基坐标系）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="115"/>
        <source>{0} mm off the axis of {1}</source>
        <translation>偏离 {1} 的轴线 {0} mm</translation>
    </message>
    <message>
        <location filename="../../calib_gui/robot_wiring.py" line="66"/>
        <source>Laser</source>
        <translation>激光</translation>
    </message>
    <message>
        <location filename="../../calib_gui/robot_wiring.py" line="74"/>
        <source>⚠ {0} FAULT: {1}</source>
        <translation>⚠ {0}故障：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/robot_wiring.py" line="76"/>
        <source>⏸ {0}: no data</source>
        <translation>⏸ {0}：无数据</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="123"/>
        <source>{0} / new row {1}</source>
        <extracomment>Auto-record waits this long after ALIGNED and records only if the laser still says ALIGNED (a jog that only crosses the beam records nothing). ... and only if the TCP moved this far (mm) since the last auto-recorded touch (one record per touch).</extracomment>
        <translation>{0} / 新行 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="125"/>
        <source> (slave)</source>
        <translation>（从机器人）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="125"/>
        <source> (master)</source>
        <translation>（主机器人）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="140"/>
        <source>Record touch: no robot connected (Robot dock: choose a driver, Connect)</source>
        <translation>记录触点：未连接机器人（机器人面板：选择驱动，点击“连接”）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="143"/>
        <source>Record touch: select the touch row to record into first</source>
        <translation>记录触点：请先选择要记录到的触点行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="160"/>
        <source>Record touch: {0}</source>
        <translation>记录触点：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="173"/>
        <source>Record {0} from the controller</source>
        <translation>从控制器记录 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="175"/>
        <source>, joints {0}</source>
        <translation>，关节 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="176"/>
        <source> (no external axes mapped: type the joint values)</source>
        <translation>（未映射外部轴：请输入关节值）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="178"/>
        <source>, track {0}</source>
        <translation>，导轨 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="178"/>
        <source> (no track axis named: type the track value)</source>
        <translation>（未指定导轨轴：请输入导轨位置）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="181"/>
        <source>Recorded {0} from {1}</source>
        <translation>已从 {1} 记录 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="182"/>
        <source> - laser aligned</source>
        <translation> - 激光已对准</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="277"/>
        <source>World frame: {0}</source>
        <extracomment>Whether the last world change re-expressed the results (True) or needed a solve.</extracomment>
        <translation>世界坐标系：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="277"/>
        <source>first robot</source>
        <translation>第一台机器人</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="278"/>
        <source>World frame: {0}&apos;s base</source>
        <translation>世界坐标系：{0} 的基坐标</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="279"/>
        <source> (frames re-expressed, no refit)</source>
        <translation>（坐标系已换算，未重新拟合）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="294"/>
        <source>Cannot apply the suggestion: {0} is not a touch</source>
        <translation>无法应用建议：{0} 不是触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="304"/>
        <source>Cannot apply the suggestion: {0} is gone</source>
        <translation>无法应用建议：{0} 已不存在</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="311"/>
        <source>{0} changed since the suggestion: not applied</source>
        <translation>{0} 在建议后已被修改：未应用</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="315"/>
        <source>Did you mean: {0} ({1})</source>
        <translation>是否应为：{0}（{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="316"/>
        <source>Applied: {0} (Undo takes it back)</source>
        <translation>已应用：{0}（可撤销）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="335"/>
        <location filename="../../calib_gui/session/scheduler.py" line="177"/>
        <source>could not solve: {0}</source>
        <translation>无法求解：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="54"/>
        <source>Apply: {0}{1} {2} → {3}</source>
        <translation>应用：{0}{1} {2} → {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="121"/>
        <source>One click changes this value (Undo takes it back)</source>
        <translation>单击即修改此值（可撤销）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="113"/>
        <source>A new row for that touch, its readings empty: touch it and type what the pendant reads</source>
        <translation>为该触点新建一行，读数为空：触碰后输入示教器的读数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="53"/>
        <source>If {0}: {1}{2} → {3}</source>
        <translation>若是 {0}：{1}{2} → {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="123"/>
        <source>Only one of {0} is typed wrong: click this only if you know it is {1}</source>
        <translation>{0} 中只有一个输错：仅当确知是 {1} 时才点击</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="150"/>
        <source>: suspect {0}</source>
        <translation>：可疑 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="151"/>
        <location filename="../../calib_gui/session/scheduler.py" line="190"/>
        <source> (+{0} more)</source>
        <translation>（另有 {0} 项）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="152"/>
        <source>✖ {0} {1}{2}{3}</source>
        <translation>✖ {0} {1}{2}{3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="35"/>
        <source>outlier</source>
        <extracomment>Code words of the core shown as they are in English (a touch&apos;s flag, a verdict&apos;s state, a slip kind), by value.</extracomment>
        <translation>离群点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="36"/>
        <source>one of</source>
        <translation>候选之一</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="37"/>
        <source>suspect</source>
        <translation>可疑</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="38"/>
        <source>unchecked</source>
        <translation>无法检验</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="111"/>
        <location filename="../../calib_gui/core_text.py" line="39"/>
        <source>consistent</source>
        <translation>一致</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="40"/>
        <source>inconsistent</source>
        <translation>不一致</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="41"/>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="42"/>
        <source>laser</source>
        <translation>激光</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="43"/>
        <source>visual</source>
        <translation>目视</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="124"/>
        <location filename="../../calib_gui/core_text.py" line="44"/>
        <source>master</source>
        <translation>主机器人</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="127"/>
        <location filename="../../calib_gui/core_text.py" line="45"/>
        <source>slave</source>
        <translation>从机器人</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="47"/>
        <source>X Y Z</source>
        <translation>X Y Z 坐标</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="48"/>
        <source>joints</source>
        <translation>关节值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="49"/>
        <source>track value</source>
        <translation>导轨位置值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="51"/>
        <source>sign</source>
        <translation>符号</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="52"/>
        <source>swap</source>
        <translation>数字对调</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="53"/>
        <source>digit</source>
        <translation>错一位数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="54"/>
        <source>decimal</source>
        <translation>小数点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="55"/>
        <source>columns</source>
        <translation>列对调</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="62"/>
        <source>{0}: no such file or folder</source>
        <extracomment>errno -&gt; what the GUI says when a file cannot be read or written, ``{0}`` the file&apos;s name (the system&apos;s own words, ``OSError.strerror``, are in the language the system was installed in).</extracomment>
        <translation>{0}：文件或文件夹不存在</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="63"/>
        <source>{0}: permission denied</source>
        <translation>{0}：权限不足</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="64"/>
        <source>{0}: operation not permitted</source>
        <translation>{0}：不允许此操作</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="65"/>
        <source>{0}: no space left on the disk</source>
        <translation>{0}：磁盘空间不足</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="66"/>
        <source>{0}: the disk is read-only</source>
        <translation>{0}：磁盘为只读</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="67"/>
        <source>{0}: already exists</source>
        <translation>{0}：已存在</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="68"/>
        <source>{0}: is a folder, not a file</source>
        <translation>{0}：是文件夹，不是文件</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="69"/>
        <source>{0}: a part of the path is a file, not a folder</source>
        <translation>{0}：路径中的某一部分是文件，不是文件夹</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="70"/>
        <source>{0}: the name is too long</source>
        <translation>{0}：名称太长</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="71"/>
        <source>{0}: in use by another program</source>
        <translation>{0}：正被其他程序使用</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="74"/>
        <source>{0}: disk quota exceeded</source>
        <translation>{0}：超出磁盘配额</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="109"/>
        <source> (expected {0})</source>
        <translation>（应为 {0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="18"/>
        <source>axis &apos;{0}&apos; is not solved</source>
        <extracomment>Source file of the core -&gt; the templates of the Notes it makes.</extracomment>
        <translation>轴“{0}”未求解</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="21"/>
        <location filename="../../calib_gui/core_notes.py" line="63"/>
        <location filename="../../calib_gui/core_notes.py" line="67"/>
        <location filename="../../calib_gui/core_notes.py" line="80"/>
        <location filename="../../calib_gui/core_notes.py" line="118"/>
        <source>cannot be solved</source>
        <translation>无法求解</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="22"/>
        <source>the circle fit fails near the data: no uncertainty</source>
        <translation>在数据附近圆拟合失败：无法给出不确定度</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="25"/>
        <source>{0}: consistent (chi2 {1:.1f} / {2} dof, limit {3:.1f})</source>
        <translation>{0}：一致（卡方 {1:.1f} / 自由度 {2}，限值 {3:.1f}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="26"/>
        <source>{0}: inconsistent (chi2 {1:.1f} / {2} dof, limit {3:.1f})</source>
        <translation>{0}：不一致（卡方 {1:.1f} / 自由度 {2}，限值 {3:.1f}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="27"/>
        <source>{0}: no redundant touches: the fit cannot be tested</source>
        <translation>{0}：没有冗余触点：拟合无法检验</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="28"/>
        <source>{0}: no single touch explains it (more than one bad touch, or touch_sigma too small)</source>
        <translation>{0}：没有单个触点能解释（不止一个坏触点，或 touch_sigma 太小）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="29"/>
        <source>{0}: {1} is the outlier (without it chi2 {2:.1f} / {3} dof)</source>
        <translation>{0}：{1} 是离群点（去掉它后卡方 {2:.1f} / 自由度 {3}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="32"/>
        <source>{0}: {1} is the outlier: a typing slip explains it (without {2} the rest would fit too, but no slip explains them as well)</source>
        <translation>{0}：{1} 是离群点：可用输入错误解释（去掉 {2} 其余触点也能吻合，但没有输入错误能同样好地解释它们）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="33"/>
        <source>{0}: {1}: touch one of them again</source>
        <translation>{0}：{1}：请重新触碰其中之一</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="40"/>
        <source>(not predictable)</source>
        <translation>（无法预测）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="43"/>
        <source>axis &apos;{0}&apos;: feature &apos;{1}&apos; is only {2:.3g} {3} from the axis: use a feature about {4:.3g} {3} out: the direction sigma drops from {5} to {6} {7}</source>
        <translation>轴“{0}”：特征“{1}”距轴仅 {2:.3g} {3}：请用距轴约 {4:.3g} {3} 的特征：方向 σ 由 {5} 降至 {6} {7}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="44"/>
        <source>axis &apos;{0}&apos;: its touches span only {1:.3g} {2} of its travel: touch at {3:.3g} {2} too (if the axis reaches it): the direction sigma drops from {4} to {5} {6}</source>
        <translation>轴“{0}”：触点只覆盖行程的 {1:.3g} {2}：请再在 {3:.3g} {2} 处触碰（若轴能到达）：方向 σ 由 {4} 降至 {5} {6}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="45"/>
        <source>axis &apos;{0}&apos;: its touches span only {1}: touch at {2} too (if the axis reaches it): the origin sigma across the axis drops from {3} to {4} {5}</source>
        <translation>轴“{0}”：触点只覆盖 {1}：请再在 {2} 处触碰（若轴能到达）：原点垂直于轴的 σ 由 {3} 降至 {4} {5}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="46"/>
        <source>axis &apos;{0}&apos;: touches at {1} and {2} are nearly the same joint value: move the one at {2} to {3}: the origin sigma across the axis goes from {4} to {5} {6}</source>
        <translation>轴“{0}”：{1} 与 {2} 处的触点关节值几乎相同：把 {2} 处的移到 {3}：原点垂直于轴的 σ 由 {4} 变为 {5} {6}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="47"/>
        <source>badly spread</source>
        <translation>分布不佳</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="48"/>
        <source>nearly on one line</source>
        <translation>几乎共线</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="50"/>
        <source>pair {0}-{1}: the touched points are {2} (rotation condition number {3:.3g}): touch a point about {4:.3g} {5} off the line, near ({6}) in {0}&apos;s base: the rotation sigma drops from {7} to {8} {9}</source>
        <translation>机器人对 {0}-{1}：触碰点{2}（旋转条件数 {3:.3g}）：请在偏离该直线约 {4:.3g} {5} 处再触碰一点，靠近 {0} 基坐标中的 ({6})：旋转 σ 由 {7} 降至 {8} {9}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="55"/>
        <source>no tolerance and no sigma</source>
        <translation>无公差且无 σ</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="56"/>
        <source>not computed</source>
        <translation>未计算</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="59"/>
        <source>|deviation| &lt;= 3 sigma (no tolerance given)</source>
        <translation>|偏差| &lt;= 3σ（未给公差）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="60"/>
        <source>|deviation| &lt;= {0:g} (tolerance)</source>
        <translation>|偏差| &lt;= {0:g}（公差）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="69"/>
        <location filename="../../calib_gui/core_notes.py" line="88"/>
        <source>plan &apos;{0}&apos;: touch sigma must be positive, got {1:g}</source>
        <translation>规划“{0}”：触点 σ 必须为正，输入为 {1:g}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="70"/>
        <location filename="../../calib_gui/core_notes.py" line="89"/>
        <source>plan &apos;{0}&apos;: {1}</source>
        <translation>规划“{0}”：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="76"/>
        <source>unknown point pattern &apos;{0}&apos; (use paper, box, plane or line)</source>
        <translation>未知点位样式“{0}”（可用 paper、box、plane 或 line）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="84"/>
        <source>plan &apos;{0}&apos; has {1} axis entries, the layout has {2} axes</source>
        <translation>规划“{0}”有 {1} 个轴条目，而布局有 {2} 个轴</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="85"/>
        <source>plan &apos;{0}&apos;: axis &apos;{1}&apos; feature radius must be positive, got {2:g}</source>
        <translation>规划“{0}”：轴“{1}”的特征半径必须为正，输入为 {2:g}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="86"/>
        <source>plan &apos;{0}&apos;: fit &apos;{1}&apos; reports no uncertainty</source>
        <translation>规划“{0}”：拟合“{1}”不给出不确定度</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="87"/>
        <source>plan &apos;{0}&apos;: only {1} of {2} axes can be solved</source>
        <translation>规划“{0}”：{2} 个轴中只有 {1} 个可求解</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="98"/>
        <source>angles: expected numbers like -30,0,30,60 or a range like -30..60:4, got &apos;{0}&apos;</source>
        <translation>角度：应为 -30,0,30,60 这样的数值或 -30..60:4 这样的范围，输入为“{0}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="99"/>
        <source>plan &apos;{0}&apos;: expected {1} angle lists separated by &apos;/&apos;, got {2}</source>
        <translation>规划“{0}”：应有 {1} 组用“/”分隔的角度，实际 {2} 组</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="100"/>
        <source>plan &apos;{0}&apos;: radius after &apos;@&apos; must be a number, got &apos;{1}&apos;</source>
        <translation>规划“{0}”：“@”后的半径必须是数字，输入为“{1}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="106"/>
        <source>track plan &apos;{0}&apos;: touch sigma must be positive, got {1:g}</source>
        <translation>导轨规划“{0}”：触点 σ 必须为正，输入为 {1:g}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="107"/>
        <source>track plan &apos;{0}&apos;: {1}</source>
        <translation>导轨规划“{0}”：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="112"/>
        <source>residuals too large</source>
        <translation>残差过大</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="113"/>
        <source>residuals too small</source>
        <translation>残差过小</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="114"/>
        <source>too few redundant touches</source>
        <translation>冗余触点太少</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="115"/>
        <source>too few redundant touches ({0} at dof {1})</source>
        <translation>冗余触点太少（自由度 {1} 时{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="122"/>
        <source>columns swapped</source>
        <translation>列填反</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="123"/>
        <source>decimal point shifted</source>
        <translation>小数点错位</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="125"/>
        <source>one digit off</source>
        <translation>一位数字输错</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="126"/>
        <source>sign slip</source>
        <translation>符号输错</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="129"/>
        <source>two digits swapped</source>
        <translation>两位数字颠倒</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="130"/>
        <source>{0} (or {1})</source>
        <translation>{0}（或 {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="131"/>
        <source>{0} +- {1}</source>
        <translation>{0} ± {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="132"/>
        <source>{0} {1}</source>
        <translation>{0} {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="133"/>
        <source>{0} {1}: typed {2} {3}, the touched point fits {4} {3}: {5}?</source>
        <translation>{0} {1}：输入为 {2} {3}，触碰点符合 {4} {3}：{5}？</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="134"/>
        <source>{0} {1}: typed {2}, the other touches say {3}: {4}?</source>
        <translation>{0} {1}：输入为 {2}，其他触点表明应为 {3}：{4}？</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="148"/>
        <source>inconsistent: loop misses by {0} {1} against {2} expected; do not load</source>
        <translation>不一致：闭环偏差 {0} {1}，预期 {2}；请勿载入控制器</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="149"/>
        <source>inconsistent: residuals {0} {1} against {2} expected; do not load</source>
        <translation>不一致：残差 {0} {1}，预期 {2}；请勿载入控制器</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="150"/>
        <source>inconsistent: {0}; do not load</source>
        <translation>不一致：{0}；请勿载入控制器</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="151"/>
        <source>loop {0} does not close: {1} {2} at the working point (expected {3}; chi2 {4:.1f} / {5} dof)</source>
        <translation>闭环 {0} 不闭合：工作点处 {1} {2}（预期 {3}；卡方 {4:.1f} / 自由度 {5}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="152"/>
        <source>{0}: failed: {1}</source>
        <translation>{0}：失败：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="153"/>
        <source>{0}; did you mean: {1}</source>
        <translation>{0}；是否应为：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="154"/>
        <source>{0}; nominal check failed: {1}</source>
        <translation>{0}；名义值检查不合格：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="159"/>
        <source>point: expected 3 finite numbers X Y Z</source>
        <translation>点：应为 3 个有限数值 X Y Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="160"/>
        <source>positioner &apos;{0}&apos; has no solved measurement by &apos;{1}&apos; (measured by: {2})</source>
        <translation>变位机“{0}”没有由“{1}”完成的已求解测量（测量者：{2}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="161"/>
        <source>positioner &apos;{0}&apos; has {1} axes, got {2} joint values</source>
        <translation>变位机“{0}”有 {1} 个轴，输入了 {2} 个关节值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="162"/>
        <source>positioner &apos;{0}&apos; is measured by {1}, not connected to the world &apos;{2}&apos; by any solved pair</source>
        <translation>变位机“{0}”由 {1} 测量，未通过任何已求解的机器人对与世界坐标系“{2}”相连</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="163"/>
        <source>positioner &apos;{0}&apos; is not in the session (positioners: {1})</source>
        <translation>会话中没有变位机“{0}”（现有变位机：{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="164"/>
        <source>positioner &apos;{0}&apos; is not solved</source>
        <translation>变位机“{0}”未求解</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="165"/>
        <source>positioner &apos;{0}&apos; is not solved ({1})</source>
        <translation>变位机“{0}”未求解（{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="166"/>
        <source>positioner &apos;{0}&apos;: joint values must be finite numbers</source>
        <translation>变位机“{0}”：关节值必须是有限数值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="167"/>
        <source>positioner &apos;{0}&apos;: {1}</source>
        <translation>变位机“{0}”：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="168"/>
        <source>robot &apos;{0}&apos; is not connected to the world &apos;{1}&apos; by any solved pair</source>
        <translation>机器人“{0}”未通过任何已求解的机器人对与世界坐标系“{1}”相连</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="169"/>
        <source>robot &apos;{0}&apos; is not on a solved track: it has no track value</source>
        <translation>机器人“{0}”不在已求解的导轨上：没有导轨位置</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="170"/>
        <source>robot TCP: expected 3 finite numbers X Y Z</source>
        <translation>机器人 TCP：应为 3 个有限数值 X Y Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="171"/>
        <source>unknown robot &apos;{0}&apos; (robots are: {1})</source>
        <translation>未知机器人“{0}”（现有机器人：{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="174"/>
        <source>loop {0} does not close: {1:.3g} {2} at the working point, {3:.3g} {2} expected (chi2 {4:.1f}, {5} dof){6}</source>
        <translation>闭环 {0} 不闭合：工作点处 {1:.3g} {2}，预期 {3:.3g} {2}（卡方 {4:.1f}，自由度 {5}）{6}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="175"/>
        <source>robot &apos;{0}&apos; is not connected to the world &apos;{1}&apos; by any solved pair: its base is unknown</source>
        <translation>机器人“{0}”未通过任何已求解的机器人对与世界坐标系“{1}”相连：其基坐标未知</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="178"/>
        <source>positioner &apos;{0}&apos; measured by {1} has no covariance (fit &apos;{2}&apos;): left out of the network fit (use fit known_angles)</source>
        <translation>由 {1} 测量的变位机“{0}”没有协方差（拟合“{2}”）：不参与网络拟合（请用 known_angles 拟合）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="179"/>
        <source>positioner &apos;{0}&apos; measured by {1}: axis &apos;{2}&apos; is built on feature &apos;{3}&apos;, the measurement by {4} on &apos;{5}&apos;: their axis-1 frames differ, so it is left out of the network fit</source>
        <translation>由 {1} 测量的变位机“{0}”：轴“{2}”基于特征“{3}”，而 {4} 的测量基于“{5}”：两者的轴 1 坐标系不同，因此不参与网络拟合</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="180"/>
        <source>positioner &apos;{0}&apos; measured by {1}: its first solved axis differs from the measurement by {2}: left out of the network fit</source>
        <translation>由 {1} 测量的变位机“{0}”：其第一个已求解轴与 {2} 的测量不同：不参与网络拟合</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="183"/>
        <source>a rigid transform needs 3 non-collinear points</source>
        <translation>刚体变换需要 3 个不共线的点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="184"/>
        <source>pair {0}-{1} needs at least {2} enabled touches, got {3} ({4})</source>
        <translation>机器人对 {0}-{1} 至少需要 {2} 个启用的触点，实际 {3} 个（{4}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="185"/>
        <source>the paper&apos;s method needs P1..P4</source>
        <translation>论文方法需要 P1..P4</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="186"/>
        <source>the paper&apos;s method uses only the first 4 touches ({0}); least_squares would use all {1}</source>
        <translation>论文方法只用前 4 个触点（{0}）；least_squares 会用全部 {1} 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="187"/>
        <location filename="../../calib_gui/core_notes.py" line="199"/>
        <location filename="../../calib_gui/core_notes.py" line="208"/>
        <source>touch is incomplete and was left out of the fit</source>
        <translation>触点不完整，未参与拟合</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="190"/>
        <source>all touches of axis &apos;{0}&apos; are at one {1} value ({2:g} {3}): the axis must turn between touches</source>
        <translation>轴“{0}”的所有触点都在同一 {1} 值（{2:g} {3}）：两次触碰之间轴必须转动</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="191"/>
        <source>all touches of linear axis &apos;{0}&apos; are at one {1} value ({2:g} {3}): the axis must move between touches</source>
        <translation>直线轴“{0}”的所有触点都在同一 {1} 值（{2:g} {3}）：两次触碰之间轴必须移动</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="192"/>
        <source>axis &apos;{0}&apos; cannot be placed at home: its touches are at {1} != 0 and axis &apos;{1}&apos; is not solved</source>
        <translation>轴“{0}”无法放到零位：其触点在 {1} != 0 处，而轴“{1}”未求解</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="193"/>
        <source>axis &apos;{0}&apos; needs at least 3 enabled touches, got {1}</source>
        <translation>轴“{0}”至少需要 3 个启用的触点，实际 {1} 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="194"/>
        <source>axis &apos;{0}&apos; needs touches at 3 or more different {1} values, got {2}</source>
        <translation>轴“{0}”需要在 3 个或更多不同的 {1} 值处触碰，实际 {2} 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="195"/>
        <source>axis &apos;{0}&apos;: fit &apos;circle&apos; needs 3 touches of feature &apos;{1}&apos;, got {2}</source>
        <translation>轴“{0}”：circle 拟合需要特征“{1}”的 3 个触点，实际 {2} 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="196"/>
        <source>axis {0} of {1} is not calibrated: its joint value must be 0</source>
        <translation>{1} 的轴 {0} 未标定：其关节值必须为 0</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="197"/>
        <source>fit &apos;circle&apos; has no linear axes: use known_angles</source>
        <translation>circle 拟合不支持直线轴：请用 known_angles</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="198"/>
        <source>positioner &apos;{0}&apos; could not be fitted: {1}</source>
        <translation>变位机“{0}”无法拟合：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="200"/>
        <source>touches of axis &apos;{0}&apos;</source>
        <translation>轴“{0}”的触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="203"/>
        <source>all touches of the track of robot &apos;{0}&apos; are at one track value ({1:g} {2}): the track must move between touches</source>
        <translation>机器人“{0}”导轨的所有触点都在同一导轨位置（{1:g} {2}）：两次触碰之间导轨必须移动</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="204"/>
        <source>pair {0}-{1} needs at least 3 enabled touches, got {2} (a rigid transform needs 3 non-collinear points)</source>
        <translation>机器人对 {0}-{1} 至少需要 3 个启用的触点，实际 {2} 个（刚体变换需要 3 个不共线的点）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="205"/>
        <source>pair {0}-{1}: a slave on a track needs method least_squares</source>
        <translation>机器人对 {0}-{1}：在导轨上的从机器人需要 least_squares 方法</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="206"/>
        <source>pair {0}-{1}: the slave&apos;s track is not determined: touch at 2 or more track values, or add a &apos;tracks&apos; entry for robot &apos;{1}&apos;</source>
        <translation>机器人对 {0}-{1}：从机器人的导轨无法确定：请在 2 个或更多导轨位置触碰，或为机器人“{1}”添加 tracks 条目</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="207"/>
        <source>pair {0}-{1}: the touches do not determine the slave&apos;s base and its track</source>
        <translation>机器人对 {0}-{1}：这些触点无法确定从机器人的基坐标及其导轨</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="209"/>
        <source>track of robot &apos;{0}&apos; needs at least {1} enabled touches, got {2}</source>
        <translation>机器人“{0}”的导轨至少需要 {1} 个启用的触点，实际 {2} 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="319"/>
        <source>P4 lies on the normal through the centre of P1..P3: X is undefined</source>
        <translation>P4 位于过 P1..P3 圆心的法线上：X 方向无法确定</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="320"/>
        <source>master and slave point counts differ ({0} vs {1})</source>
        <translation>主、从机器人点数不同（{0} 对 {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="321"/>
        <source>the three touches</source>
        <translation>这三个触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="322"/>
        <source>the touches</source>
        <translation>这些触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="90"/>
        <location filename="../../calib_gui/core_notes.py" line="104"/>
        <location filename="../../calib_gui/core_notes.py" line="323"/>
        <source>touches</source>
        <translation>触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="30"/>
        <source>{0}: {1} is the outlier (without it chi2 {2:.1f} / {3} dof; without {4} the rest would fit too, but with chi2 {5:.1f} or more)</source>
        <translation>{0}：{1} 是离群点（去掉它后卡方 {2:.1f} / 自由度 {3}；去掉 {4} 其余触点也能吻合，但卡方为 {5:.1f} 或更大）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="31"/>
        <source>{0}: {1} is the outlier, but without it the rest is still inconsistent (chi2 {2:.1f} / {3} dof, limit {4:.1f}): another touch may be off too, or touch_sigma is too small</source>
        <translation>{0}：{1} 是离群点，但去掉它后其余触点仍不一致（卡方 {2:.1f} / 自由度 {3}，限值 {4:.1f}）：可能还有别的触点有误，或 touch_sigma 设得太小</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="36"/>
        <source>one more point near ({0}) in {1}&apos;s base would tell which</source>
        <translation>在 {1} 基座坐标系中 ({0}) 附近再触碰一个点即可确定是哪一个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="37"/>
        <source>one more touch of axis &apos;{0}&apos; at {1} would tell which</source>
        <translation>在 {1} 处再触碰一次轴“{0}”即可确定是哪一个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="41"/>
        <source>any size</source>
        <translation>任意大小</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="49"/>
        <source>pair {0}-{1}: a slip of up to {2:.3g} {3} along {4} in a reading of {5} passes the test unseen (a tens digit typed wrong there is not found): touch a point about {6:.3g} {3} off along {4}, near ({7}) in {0}&apos;s base: then a slip hides only up to {8:.3g} {3}</source>
        <translation>机器人对 {0}-{1}：{5} 的读数沿 {4} 方向至多 {2:.3g} {3} 的输错可通过检验而不被发现（此处十位数字输错无法查出）：请沿 {4} 方向偏离约 {6:.3g} {3} 再触碰一点，靠近 {0} 基坐标中的 ({7})：之后隐藏的输错至多 {8:.3g} {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="51"/>
        <source>up to {0:.3g} {1}</source>
        <translation>至多 {0:.3g} {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="52"/>
        <source>{0}; touch at {1} too (if the axis reaches it): then a slip of {2:.2g} {3} or more is named</source>
        <translation>{0}；请再在 {1} 处触碰（若轴能到达）：之后 {2:.2g} {3} 及以上的输错都能被指认</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="57"/>
        <source>{0}.tolerance.{1}: must be a positive number, got {2!r}; ignored</source>
        <translation>{0}.tolerance.{1}：必须为正数，实际为 {2!r}；已忽略</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="58"/>
        <source>{0}.tolerance: expected a mapping of quantity: tolerance, ignored</source>
        <translation>{0}.tolerance：应为“量: 公差”的映射，已忽略</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="64"/>
        <source>the fit already leaves out {0}, and without this touch too the rest cannot be solved</source>
        <translation>拟合已排除 {0}，再去掉此触点，其余触点无法求解</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="68"/>
        <source>error at 1 m (mm)</source>
        <translation>1 m 处误差 (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="71"/>
        <source>points</source>
        <translation>点数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="72"/>
        <source>rotation (deg)</source>
        <translation>旋转 (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="73"/>
        <source>rotation condition number</source>
        <translation>旋转条件数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="74"/>
        <source>translation at centroid (mm)</source>
        <translation>质心处平移 (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="75"/>
        <source>translation at working point (mm)</source>
        <translation>工作点处平移 (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="79"/>
        <source>axis angle (deg)</source>
        <translation>轴夹角 (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="81"/>
        <source>frame rotation (deg)</source>
        <translation>坐标系旋转 (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="82"/>
        <source>frame translation (mm)</source>
        <translation>坐标系平移 (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="83"/>
        <source>link length (mm)</source>
        <translation>连杆长度 (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="91"/>
        <source>{0} direction (deg)</source>
        <translation>{0} 方向 (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="92"/>
        <source>{0} origin across (mm)</source>
        <translation>{0} 原点横向 (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="93"/>
        <source>{0} origin along (mm)</source>
        <translation>{0} 原点沿轴 (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="94"/>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="73"/>
        <source>{0} radius (mm)</source>
        <translation>{0} 半径 (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="95"/>
        <source>{0} scale</source>
        <translation>{0} 比例</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="103"/>
        <source>base error from the travel at {0:g} mm (mm)</source>
        <translation>行程 {0:g} mm 处的基座误差 (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="105"/>
        <source>track direction (deg)</source>
        <translation>导轨方向 (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="108"/>
        <source>track scale (ppm)</source>
        <translation>导轨比例 (ppm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="128"/>
        <location filename="../../calib_gui/panels/verdict.py" line="49"/>
        <source>track</source>
        <translation>导轨位置</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="135"/>
        <source>{0} {1}{2}</source>
        <translation>{0} {1}{2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="138"/>
        <source>degrees</source>
        <translation>度</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="139"/>
        <source>every joint value is within +-2*pi (arcs of a few degrees)</source>
        <translation>所有关节值都在 ±2*pi 以内（只有几度的圆弧）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="140"/>
        <source>joint values up to {0:.4g} exceed 2*pi</source>
        <translation>关节值最大 {0:.4g}，超过 2*pi</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="141"/>
        <source>lengths look like m but the session says mm: every coordinate is within {0:.3g} mm, implausible for a robot cell (a reach of less than {1:g} mm)</source>
        <translation>长度看起来是 m，但会话单位是 mm：所有坐标都在 {0:.3g} mm 以内，对机器人工作站不合理（工作范围小于 {1:g} mm）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="142"/>
        <source>lengths look like mm but the session says {0}: coordinates reach {1:,.0f} {0} ({2:,.0f} m), implausible for a robot cell (&gt; {3:g} m)</source>
        <translation>长度看起来是 mm，但会话单位是 {0}：坐标达到 {1:,.0f} {0}（{2:,.0f} m），对机器人工作站不合理（&gt; {3:g} m）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="143"/>
        <source>lengths look like mm but the session says {0}: coordinates reach {1:,.0f} {0}, implausible for a robot cell (&gt; {2:g} m)</source>
        <translation>长度看起来是 mm，但会话单位是 {0}：坐标达到 {1:,.0f} {0}，对机器人工作站不合理（&gt; {2:g} m）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="144"/>
        <source>radians</source>
        <translation>弧度</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="145"/>
        <source>{0}: joint values look like {1} but the session says {2} ({3}): refit with {4} is consistent (chi2 {5:.0f} / {6})</source>
        <translation>{0}：关节值看起来是{1}，但会话单位是 {2}（{3}）：按 {4} 重新拟合是一致的（卡方 {5:.0f} / {6}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="212"/>
        <source>-name &quot;...&quot; or a SECTION: line</source>
        <translation>-name &quot;...&quot; 或 SECTION: 行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="213"/>
        <source>-{0} of {1!r} is {2!r}</source>
        <translation>{1!r} 的 -{0} 为 {2!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="214"/>
        <source>ROBOT: or SINGLE: instances</source>
        <translation>ROBOT: 或 SINGLE: 实例</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="215"/>
        <source>a first line like MOC:CFG_1.0:6:0::</source>
        <translation>形如 MOC:CFG_1.0:6:0:: 的首行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="216"/>
        <source>a number</source>
        <translation>一个数字</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="217"/>
        <source>base frame of {0!r} has a zero quaternion</source>
        <translation>{0!r} 的基坐标系四元数为零</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="218"/>
        <location filename="../../calib_gui/core_notes.py" line="259"/>
        <location filename="../../calib_gui/core_notes.py" line="278"/>
        <location filename="../../calib_gui/core_notes.py" line="285"/>
        <source>cannot read {0!r}</source>
        <translation>无法读取 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="219"/>
        <source>not a cfg file</source>
        <translation>不是 cfg 文件</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="221"/>
        <source>u0..u3 not all 0</source>
        <translation>u0..u3 不全为 0</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="222"/>
        <source>wobjdata {0} cannot be read</source>
        <translation>无法读取 wobjdata {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="225"/>
        <source>$config.dat/$machine.dat, MOC.cfg, a RAPID module, a TP .LS, UFRAME.CND or a .script</source>
        <translation>$config.dat/$machine.dat、MOC.cfg、RAPID 模块、TP .LS、UFRAME.CND 或 .script</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="226"/>
        <source>PR[m,1..6]=value lines</source>
        <translation>PR[m,1..6]=值 的行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="227"/>
        <source>SYSFRAME.VA is a listing the controller does not load (it loads SYSFRAME.SV)</source>
        <translation>SYSFRAME.VA 是控制器不会载入的列表文件（控制器载入 SYSFRAME.SV）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="228"/>
        <source>a TP program from fanuc.write_program to set the frames</source>
        <translation>由 fanuc.write_program 生成的设置坐标系的 TP 程序</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="229"/>
        <source>a frame in the file</source>
        <translation>文件中的一个坐标系</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="230"/>
        <source>no frame {0!r} to patch</source>
        <translation>没有可修补的坐标系 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="231"/>
        <source>not a controller file BaseCal reads</source>
        <translation>不是 BaseCal 可读取的控制器文件</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="232"/>
        <source>{0} is not set element by element; cannot patch it in place</source>
        <translation>{0} 不是逐元素设置的；无法原位修补</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="235"/>
        <source>frame</source>
        <translation>坐标系</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="236"/>
        <source>names that differ after the controller&apos;s rules</source>
        <translation>按控制器规则转换后仍互不相同的名称</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="237"/>
        <source>no frame found</source>
        <translation>未找到坐标系</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="238"/>
        <source>no free {0} left for {1!r}</source>
        <translation>没有空闲的 {0} 可分配给 {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="239"/>
        <source>one frame per {0}</source>
        <translation>每个 {0} 一个坐标系</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="240"/>
        <source>one {0} per name</source>
        <translation>每个名称一个{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="241"/>
        <source>{0} name {1!r} is given twice</source>
        <translation>{0} 名称 {1!r} 重复</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="242"/>
        <source>{0} {1!r} would stand for both {2!r} and {3!r}</source>
        <translation>{0} {1!r} 会同时对应 {2!r} 和 {3!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="243"/>
        <source>{0} {1} for {2!r} is out of range</source>
        <translation>{2!r} 的 {0} {1} 超出范围</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="244"/>
        <source>{0} {1} is given twice</source>
        <translation>{0} {1} 重复</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="245"/>
        <source>{0} {1}..{2}</source>
        <translation>{0} {1}..{2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="248"/>
        <source>$MNUFRAME elements with X: Y: Z: / W: P: R:</source>
        <translation>含 X: Y: Z: / W: P: R: 的 $MNUFRAME 元素</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="249"/>
        <source>$MNUFRAME[{0},{1}]: lines out of order</source>
        <translation>$MNUFRAME[{0},{1}]：行顺序错乱</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="250"/>
        <source>/PROG and /MN sections</source>
        <translation>/PROG 和 /MN 段</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="251"/>
        <source>PR[{0},1..6] or PR[{0}]=P[n] before it</source>
        <translation>在其之前的 PR[{0},1..6] 或 PR[{0}]=P[n]</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="252"/>
        <source>PR[{0},{1}] is not a Cartesian element</source>
        <translation>PR[{0},{1}] 不是笛卡尔元素</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="253"/>
        <source>P[{0}] is not in /POS</source>
        <translation>P[{0}] 不在 /POS 中</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="254"/>
        <source>UFRAME[n]=PR[m] in /MN</source>
        <translation>/MN 中的 UFRAME[n]=PR[m]</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="255"/>
        <source>UFRAME[{0}] does not exist on this controller</source>
        <translation>该控制器上不存在 UFRAME[{0}]</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="256"/>
        <source>UFRAME[{0}] is set from PR[{1}], which the program does not set</source>
        <translation>UFRAME[{0}] 取自 PR[{1}]，但程序未设置该 PR</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="257"/>
        <source>X: Y: Z: then W: P: R:</source>
        <translation>先 X: Y: Z: 后 W: P: R:</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="258"/>
        <source>a Cartesian P[n] in /POS</source>
        <translation>/POS 中的笛卡尔 P[n]</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="260"/>
        <source>no $MNUFRAME array</source>
        <translation>没有 $MNUFRAME 数组</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="261"/>
        <source>not a TP program</source>
        <translation>不是 TP 程序</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="262"/>
        <location filename="../../calib_gui/core_notes.py" line="274"/>
        <source>{0}..{1}</source>
        <translation>{0}..{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="265"/>
        <source>MACHINE_DEF ROOT and $ETk_TA1KR</source>
        <translation>MACHINE_DEF ROOT 和 $ETk_TA1KR</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="266"/>
        <source>MACHINE_DEF[{0}] is out of range</source>
        <translation>MACHINE_DEF[{0}] 超出范围</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="267"/>
        <source>missing {0}</source>
        <translation>缺少 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="268"/>
        <source>more than 6 external axes</source>
        <translation>外部轴超过 6 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="269"/>
        <source>more than 6 external kinematics</source>
        <translation>外部运动学超过 6 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="271"/>
        <source>{0} has no ROOT frame</source>
        <translation>{0} 没有 ROOT 坐标系</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="272"/>
        <source>{0} is not a braced aggregate</source>
        <translation>{0} 不是花括号聚合</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="273"/>
        <source>{0}, MACHINE_DEF, $ROBROOT or FRAME $ETk_.. lines</source>
        <translation>{0}、MACHINE_DEF、$ROBROOT 或 FRAME $ETk_.. 行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="275"/>
        <source>{0}: cannot read {1!r} as a frame</source>
        <translation>{0}：无法把 {1!r} 读作坐标系</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="279"/>
        <source>pose {0} does not have six numbers</source>
        <translation>位姿 {0} 不是六个数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="282"/>
        <source>////BUSER x,y,z,rx,ry,rz after //UFRAME n</source>
        <translation>//UFRAME n 之后的 ////BUSER x,y,z,rx,ry,rz</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="283"/>
        <source>//UFRAME n blocks</source>
        <translation>//UFRAME n 块</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="284"/>
        <source>//UFRAME {0} has no ////BUSER line</source>
        <translation>//UFRAME {0} 没有 ////BUSER 行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="286"/>
        <source>no //UFRAME block</source>
        <translation>没有 //UFRAME 块</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="289"/>
        <source>controller files withheld: the calibration is marked FAIL ({0}); {1} file(s) not written (force writes them with the FAIL header)</source>
        <translation>控制器文件未写出：标定判为不合格（{0}）；{1} 个文件未写入（强制导出时会带 FAIL 文件头写入）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="290"/>
        <source>report.pdf not written: no PDF renderer installed (entry point &apos;pdf&apos; in group {0}); report.html has the same record</source>
        <translation>未写入 report.pdf：未安装 PDF 渲染器（{0} 组中的入口点 pdf）；report.html 含相同记录</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="291"/>
        <source>report.pdf not written: the PDF renderer could not be loaded ({0}: {1})</source>
        <translation>未写入 report.pdf：无法加载 PDF 渲染器（{0}：{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="292"/>
        <source>report.pdf not written: the renderer produced no file</source>
        <translation>未写入 report.pdf：渲染器未生成文件</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="293"/>
        <source>report.pdf not written: {0}: {1}</source>
        <translation>未写入 report.pdf：{0}：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="294"/>
        <source>snapshot ignored: {0}</source>
        <translation>已忽略截图：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="295"/>
        <source>{0}: cannot create export folder: it exists and is not a folder</source>
        <translation>{0}：无法创建导出文件夹：同名对象已存在且不是文件夹</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="296"/>
        <source>{0}: cannot create export folder: it is a link to {1!r}, which does not exist (share not mounted?)</source>
        <translation>{0}：无法创建导出文件夹：它是指向 {1!r} 的链接，而目标不存在（共享未挂载？）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="297"/>
        <source>{0}: cannot create export folder: {1}</source>
        <translation>{0}：无法创建导出文件夹：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="298"/>
        <source>{0}: cannot create export folder: {1} bundles named {2} already exist</source>
        <translation>{0}：无法创建导出文件夹：已有 {1} 个名为 {2} 的结果包</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="299"/>
        <source>{0}: cannot write export: {1}</source>
        <translation>{0}：无法写入导出：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="302"/>
        <source>$config.dat, MOC.cfg, a RAPID module, a TP .LS, UFRAME.CND or a .script</source>
        <translation>$config.dat、MOC.cfg、RAPID 模块、TP .LS、UFRAME.CND 或 .script</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="303"/>
        <source>--map {0!r}: expected NEW=OLD (a frame name or key of the calibration = a key or name in the backup)</source>
        <translation>--map {0!r}：应为 NEW=OLD（标定中的坐标系名或键 = 备份中的键或名称）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="304"/>
        <source>FANUC {0}: {1} user frames, {2} frame(s) left out: {3}</source>
        <translation>FANUC {0}：只有 {1} 个用户坐标系，{2} 个坐标系未写入：{3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="305"/>
        <source>no controller file with frames in this folder</source>
        <translation>此文件夹中没有含坐标系的控制器文件</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="306"/>
        <source>no such file or folder</source>
        <translation>文件或文件夹不存在</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="307"/>
        <source>not patched: {0}</source>
        <translation>未修补：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="308"/>
        <source>{0}: --map {1}={2}: no frame {2!r} in the file (frames: {3})</source>
        <translation>{0}：--map {1}={2}：文件中没有坐标系 {2!r}（现有：{3}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="309"/>
        <source>{0}: compared only (SYSFRAME.VA is a listing; load the TP program from the bundle)</source>
        <translation>{0}：仅作比对（SYSFRAME.VA 是列表文件；请载入结果包中的 TP 程序）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="310"/>
        <source>{0}: nothing matched, not patched</source>
        <translation>{0}：没有匹配项，未修补</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="311"/>
        <source>{0}: read back {1} frames, wrote {2}</source>
        <translation>{0}：回读 {1} 个坐标系，写入的是 {2} 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="312"/>
        <source>{0}: robot {1!r} has no {2} frames (robots: {3})</source>
        <translation>{0}：机器人 {1!r} 没有 {2} 坐标系（机器人：{3}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="313"/>
        <source>{0}: the calibration has no frame for a {1} {2} file</source>
        <translation>{0}：标定结果中没有适用于 {1} {2} 文件的坐标系</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="314"/>
        <source>{0}: whose controller is this backup from? give --robot (robots: {1})</source>
        <translation>{0}：这是哪台机器人控制器的备份？请给出 --robot（机器人：{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="315"/>
        <source>{0}:{1}: {2} reads back differently from what was written</source>
        <translation>{0}:{1}：{2} 回读结果与写入不符</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="316"/>
        <source>{0}:{1}: {2} {3!r} is patched with {4} (matched by number: check it is that frame, or --map another)</source>
        <translation>{0}:{1}：{2} {3!r} 用 {4} 修补（按编号匹配：请确认是该坐标系，或用 --map 指定其他）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="324"/>
        <source>{0} are collinear (spread {1:.3g} across a line {2:.3g} long): a circle or frame needs points off the line</source>
        <translation>{0}共线（在长 {2:.3g} 的直线两侧仅离散 {1:.3g}）：圆或坐标系需要不在直线上的点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="327"/>
        <source>cannot save: {0}</source>
        <translation>无法保存：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="330"/>
        <source>no touch of the writer&apos;s form at offset {0}</source>
        <translation>偏移 {0} 处没有写入格式的触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="333"/>
        <source>a list or mapping</source>
        <translation>列表或映射</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="334"/>
        <source>line {0}: &apos;{1}&apos; is not a finite number</source>
        <translation>第 {0} 行：“{1}”不是有限数值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="338"/>
        <source>&apos;{0}&apos; cannot be converted to {1}</source>
        <translation>“{0}”无法换算为 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="339"/>
        <source>&apos;{0}&apos; is not a number (an axis letter only goes in an X, Y or Z column)</source>
        <translation>“{0}”不是数字（轴字母只能填在 X、Y 或 Z 列）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="340"/>
        <source>&apos;{0}&apos; is not part of a pose</source>
        <translation>“{0}”不属于位姿</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="341"/>
        <source>&apos;{0}&apos;: typed {1} into the {2} column</source>
        <translation>“{0}”：把 {1} 输入到了 {2} 列</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="342"/>
        <source>mixed length units in one pose</source>
        <translation>同一位姿中混用了长度单位</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="343"/>
        <source>no [x,y,z] in the robtarget</source>
        <translation>robtarget 中没有 [x,y,z]</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="344"/>
        <source>orientation quaternion</source>
        <translation>姿态四元数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="345"/>
        <source>pose: unknown value &apos;{0}&apos; (expected X Y Z and rotation A B C)</source>
        <translation>位姿：未知值“{0}”（应为 X Y Z 及旋转 A B C）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="346"/>
        <source>pose: {0} missing</source>
        <translation>位姿：缺少 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="347"/>
        <source>rotation</source>
        <translation>旋转</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="348"/>
        <source>rotation A B C</source>
        <translation>旋转 A B C</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="349"/>
        <source>the robtarget&apos;s position has {0} values, expected 3</source>
        <translation>robtarget 的位置有 {0} 个值，应为 3 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="350"/>
        <source>{0} ({1}) ignored: a touch is a position only</source>
        <translation>已忽略{0}（{1}）：触点只记录位置</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="351"/>
        <source>{0} appears twice</source>
        <translation>{0} 出现了两次</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="354"/>
        <source>&apos;{0}&apos; is not a finite number</source>
        <translation>“{0}”不是有限数值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="355"/>
        <source>&apos;{0}&apos; is not a number</source>
        <translation>“{0}”不是数字</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="356"/>
        <source>&apos;{0}&apos; is not a number (use one decimal mark, no thousands separators)</source>
        <translation>“{0}”不是数字（只用一个小数点，不要千位分隔符）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="357"/>
        <location filename="../../calib_gui/core_notes.py" line="383"/>
        <source>cannot read: {0}</source>
        <translation>无法读取：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="358"/>
        <source>column &apos;{0}&apos; takes no unit</source>
        <translation>列“{0}”不带单位</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="359"/>
        <source>expected true or false, got &apos;{0}&apos;</source>
        <translation>应为 true 或 false，输入为“{0}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="360"/>
        <source>expected {0} columns ({1!r}-separated), got {2}</source>
        <translation>应有 {0} 列（以 {1!r} 分隔），实际 {2} 列</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="361"/>
        <source>expected {0}, got &apos;{1}&apos;</source>
        <translation>应为 {0}，输入为“{1}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="362"/>
        <source>file is empty (expected a header line label,joint...,x,y,z)</source>
        <translation>文件为空（应有表头行 label,joint...,x,y,z）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="363"/>
        <source>header: column &apos;{0}&apos; appears twice</source>
        <translation>表头：列“{0}”出现了两次</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="364"/>
        <source>header: columns x, y, z not found (expected label,joint...,x,y,z)</source>
        <translation>表头：找不到 x、y、z 列（应为 label,joint...,x,y,z）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="365"/>
        <source>header: expected {0} joint columns (one per axis), got {1} ({2})</source>
        <translation>表头：应有 {0} 个关节列（每轴一列），实际 {1} 个（{2}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="366"/>
        <source>header: joint column &apos;{0}&apos; appears twice</source>
        <translation>表头：关节列“{0}”出现了两次</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="367"/>
        <source>header: the first column must be &apos;label&apos; (expected label,joint...,x,y,z)</source>
        <translation>表头：第一列必须是 label（应为 label,joint...,x,y,z）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="368"/>
        <source>header: unknown column &apos;{0}&apos; after x, y, z (allowed: {1})</source>
        <translation>表头：x、y、z 之后有未知列“{0}”（允许：{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="369"/>
        <source>is a folder, not a point file</source>
        <translation>是文件夹，不是点位文件</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="370"/>
        <source>missing value</source>
        <translation>缺少数值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="371"/>
        <location filename="../../calib_gui/core_notes.py" line="390"/>
        <source>no such file</source>
        <translation>文件不存在</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="372"/>
        <source>no touches after the header</source>
        <translation>表头之后没有触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="373"/>
        <source>unit &apos;{0}&apos; contradicts the header&apos;s &apos;{1}&apos;</source>
        <translation>单位“{0}”与表头的“{1}”矛盾</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="374"/>
        <source>unknown angle unit &apos;{0}&apos; (use {1})</source>
        <translation>未知角度单位“{0}”（可用 {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="375"/>
        <source>unknown length unit &apos;{0}&apos; (use {1})</source>
        <translation>未知长度单位“{0}”（可用 {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="378"/>
        <source>UTF-16 text (byte order mark at the start): save the session as UTF-8</source>
        <translation>UTF-16 文本（开头有字节顺序标记）：请将会话另存为 UTF-8</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="379"/>
        <source>a FIFO</source>
        <translation>一个 FIFO（命名管道）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="380"/>
        <source>a device</source>
        <translation>一个设备</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="381"/>
        <source>a socket or other special file</source>
        <translation>一个套接字或其他特殊文件</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="382"/>
        <source>binary data, not text (NUL byte at byte {0}; UTF-16 text also has them): save the session as UTF-8 text</source>
        <translation>是二进制数据而非文本（第 {0} 字节为 NUL；UTF-16 文本也有）：请将会话另存为 UTF-8 文本</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="384"/>
        <source>document is larger than the limit of {0} ({1})</source>
        <translation>文档超过 {0} 的上限（{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="385"/>
        <source>file is larger than the limit of {0}</source>
        <translation>文件超过 {0} 的上限</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="386"/>
        <source>file is larger than the limit of {0} ({1})</source>
        <translation>文件超过 {0} 的上限（{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="387"/>
        <source>is a folder, not a session file</source>
        <translation>是文件夹，不是会话文件</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="388"/>
        <source>nested more than {0} levels deep in brackets ([ and {{), the limit</source>
        <translation>嵌套超过 {0} 层括号（[ 和 {{）的上限</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="389"/>
        <source>nested more than {0} levels deep in indentation, the limit</source>
        <translation>缩进嵌套超过 {0} 层的上限</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="391"/>
        <source>no such file: it is a link to &apos;{0}&apos;, which does not exist (share not mounted?)</source>
        <translation>没有此文件：它是指向“{0}”的链接，而目标不存在（共享未挂载？）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="392"/>
        <source>not UTF-8 text (byte {0})</source>
        <translation>不是 UTF-8 文本（第 {0} 字节）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="393"/>
        <source>not a regular file ({0}): read sessions from ordinary files</source>
        <translation>不是普通文件（{0}）：请从普通文件读取会话</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="396"/>
        <source>anchors and aliases (&amp;, *) are not allowed in session files</source>
        <translation>会话文件中不允许使用锚点和别名（&amp;、*）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="397"/>
        <source>file is empty (expected a BaseCal session)</source>
        <translation>文件为空（应为 BaseCal 会话）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="398"/>
        <source>file is empty (expected {0})</source>
        <translation>文件为空（应为 {0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="399"/>
        <source>invalid YAML: nested too deeply</source>
        <translation>YAML 无效：嵌套过深</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="400"/>
        <source>invalid YAML: {0}</source>
        <translation>YAML 无效：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="401"/>
        <source>no migration from version {0}</source>
        <translation>无法从版本 {0} 迁移</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="404"/>
        <source>duplicate key</source>
        <translation>键重复</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="405"/>
        <source>expected a list of {0}, got {1}</source>
        <translation>应为由{0}组成的列表，实际为 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="406"/>
        <source>expected a list, got {0}</source>
        <translation>应为列表，实际为 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="407"/>
        <source>expected a mapping (key: value), got {0}</source>
        <translation>应为映射（键: 值），实际为 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="408"/>
        <source>expected a number, got {0}</source>
        <translation>应为数字，实际为 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="409"/>
        <source>expected a whole number &gt;= 1, got {0}</source>
        <translation>应为 &gt;= 1 的整数，实际为 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="410"/>
        <source>expected one of {0}, got &apos;{1}&apos;</source>
        <translation>应为 {0} 之一，实际为“{1}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="411"/>
        <source>expected text, got {0}</source>
        <translation>应为文本，实际为 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="412"/>
        <source>expected true or false, got {0}</source>
        <translation>应为 true 或 false，实际为 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="413"/>
        <source>expected {0} {1}, got {2}</source>
        <translation>应为 {0} 个{1}，实际为 {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="414"/>
        <source>expected {0}, got {1}</source>
        <translation>应为{0}，实际为 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="415"/>
        <source>give exactly one of {0}, got {1}</source>
        <translation>请恰好给出 {0} 之一，实际 {1} 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="416"/>
        <source>invalid text: lone surrogate \u{0:04x} (not a Unicode character)</source>
        <translation>无效文本：孤立代理项 \u{0:04x}（不是 Unicode 字符）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="417"/>
        <source>joint values</source>
        <translation>关节值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="418"/>
        <source>keys must be plain names</source>
        <translation>键必须是普通名称</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="419"/>
        <source>missing required key &apos;version&apos;</source>
        <translation>缺少必需的键 version</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="420"/>
        <source>missing required key &apos;{0}&apos;</source>
        <translation>缺少必需的键“{0}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="421"/>
        <source>must be a finite number, got {0}</source>
        <translation>必须是有限数值，实际为 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="422"/>
        <source>must be a positive number, got {0}</source>
        <translation>必须为正数，实际为 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="423"/>
        <source>must not be empty</source>
        <translation>不能为空</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="424"/>
        <source>not a BaseCal session (expected &apos;format: {0}&apos;)</source>
        <translation>不是 BaseCal 会话（应有 format: {0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="425"/>
        <source>numbers</source>
        <translation>数值</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="427"/>
        <source>unknown rotation convention &apos;{0}&apos; (use one of {1})</source>
        <translation>未知旋转约定“{0}”（可用 {1} 之一）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="428"/>
        <source>unknown unit kind (units has length and angle)</source>
        <translation>未知单位类别（units 只有 length 和 angle）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="429"/>
        <source>value {0} must be a finite number, got {1}</source>
        <translation>第 {0} 个值必须是有限数值，实际为 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="430"/>
        <source>version {0} was made by a newer BaseCal (this one reads up to {1}); please update BaseCal</source>
        <translation>版本 {0} 由更新的 BaseCal 生成（本程序最高读取 {1}）；请升级 BaseCal</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="433"/>
        <source>Tolerance {0}: must be a positive number, got {1:g}</source>
        <translation>公差 {0}：必须为正数，输入为 {1:g}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="434"/>
        <source>a pair needs two robots: add a robot first</source>
        <translation>机器人对需要两台机器人：请先添加机器人</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="435"/>
        <source>a positioner has at most {0} axes</source>
        <translation>变位机最多有 {0} 个轴</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="436"/>
        <source>a positioner needs at least one axis</source>
        <translation>变位机至少需要一个轴</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="437"/>
        <location filename="../../calib_gui/core_notes.py" line="528"/>
        <source>axis</source>
        <translation>轴</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="438"/>
        <source>every robot is already paired with {0}</source>
        <translation>每台机器人都已与 {0} 组成机器人对</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="439"/>
        <source>master and slave must be different robots</source>
        <translation>主、从机器人必须不同</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="220"/>
        <location filename="../../calib_gui/core_notes.py" line="270"/>
        <location filename="../../calib_gui/core_notes.py" line="440"/>
        <source>positioner</source>
        <translation>变位机</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="441"/>
        <source>robot</source>
        <translation>机器人</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="442"/>
        <source>robot &apos;{0}&apos; is used by {1}: change or remove that first</source>
        <translation>机器人“{0}”被 {1} 使用：请先修改或删除</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="443"/>
        <source>the {0} name must not be empty</source>
        <translation>{0}名称不能为空</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="444"/>
        <source>there is already a {0} (or robot) named &apos;{1}&apos;</source>
        <translation>已有名为“{1}”的{0}（或机器人）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="445"/>
        <source>unknown fit &apos;{0}&apos;</source>
        <translation>未知拟合“{0}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="446"/>
        <source>unknown method &apos;{0}&apos;</source>
        <translation>未知方法“{0}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="447"/>
        <source>unknown robot &apos;{0}&apos;</source>
        <translation>未知机器人“{0}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="450"/>
        <source>a name must be one line of visible text, got {0!r}</source>
        <translation>名称必须是一行可见文字，输入为 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="451"/>
        <source>a positioner has 1 to {0} axes, got {1}</source>
        <translation>变位机有 1 到 {0} 个轴，实际 {1} 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="452"/>
        <source>duplicate axis name &apos;{0}&apos;</source>
        <translation>轴名称“{0}”重复</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="453"/>
        <source>duplicate positioner &apos;{0}&apos; measured by &apos;{1}&apos;</source>
        <translation>由“{1}”测量的变位机“{0}”重复</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="454"/>
        <source>duplicate robot name &apos;{0}&apos;</source>
        <translation>机器人名称“{0}”重复</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="455"/>
        <source>expected {0} joint values (one per axis), got {1}</source>
        <translation>应有 {0} 个关节值（每轴一个），实际 {1} 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="456"/>
        <source>expected {0} joint values, got {1}</source>
        <translation>应有 {0} 个关节值，实际 {1} 个</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="457"/>
        <source>master and slave are the same robot &apos;{0}&apos;</source>
        <translation>主、从机器人是同一台机器人“{0}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="458"/>
        <source>must be a positive number, got {0!r}</source>
        <translation>必须为正数，输入为 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="460"/>
        <source>positioner name &apos;{0}&apos; is also a robot name</source>
        <translation>变位机名称“{0}”与机器人名称相同</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="461"/>
        <source>robot &apos;{0}&apos; is on two tracks</source>
        <translation>机器人“{0}”在两条导轨上</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="462"/>
        <source>robot &apos;{0}&apos; rides a track: make it the slave of the pair (track values are recorded for the slave)</source>
        <translation>机器人“{0}”在导轨上：请将其设为该机器人对的从机器人（导轨位置按从机器人记录）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="426"/>
        <location filename="../../calib_gui/core_notes.py" line="463"/>
        <source>unknown alignment method &apos;{0}&apos; (use laser or visual)</source>
        <translation>未知对准方式“{0}”（可用 laser 或 visual）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="42"/>
        <source>axis &apos;{0}&apos;: a slip of {1} in the {2} of {3} (a tens or hundreds digit) is found but cannot be named: the rest fit as well without any one of them</source>
        <translation>轴“{0}”：{3} 的 {2} 中{1}的输错（十位或百位数字）能被发现但无法指认：去掉其中任何一个，其余触点都同样吻合</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="464"/>
        <source>unknown angle unit &apos;{0}&apos; (use deg or rad)</source>
        <translation>未知角度单位“{0}”（可用 deg 或 rad）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="465"/>
        <source>unknown axis type &apos;{0}&apos; (use rotary or linear)</source>
        <translation>未知轴类型“{0}”（可用 rotary 或 linear）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="466"/>
        <source>unknown fit &apos;{0}&apos; (use {1})</source>
        <translation>未知拟合“{0}”（可用 {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="467"/>
        <source>unknown length unit &apos;{0}&apos; (use mm or m)</source>
        <translation>未知长度单位“{0}”（可用 mm 或 m）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="468"/>
        <source>unknown method &apos;{0}&apos; (use {1})</source>
        <translation>未知方法“{0}”（可用 {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="469"/>
        <source>unknown robot &apos;{0}&apos; ({1}; robots are: {2})</source>
        <translation>未知机器人“{0}”（{1}；现有机器人：{2}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="472"/>
        <source>Broken pipe</source>
        <translation>管道已断开</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="473"/>
        <source>Connection refused</source>
        <translation>连接被拒绝</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="474"/>
        <source>Connection reset by peer</source>
        <translation>连接被对方重置</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="475"/>
        <source>Connection timed out</source>
        <translation>连接超时</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="476"/>
        <source>Device or resource busy</source>
        <translation>设备或资源忙</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="477"/>
        <source>File exists</source>
        <translation>文件已存在</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="478"/>
        <source>File name too long</source>
        <translation>文件名过长</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="479"/>
        <source>Is a directory</source>
        <translation>是一个目录</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="480"/>
        <source>Network is unreachable</source>
        <translation>网络不可达</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="481"/>
        <source>No route to host</source>
        <translation>没有到主机的路由</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="482"/>
        <source>No space left on device</source>
        <translation>设备上没有空间</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="483"/>
        <source>No such file or directory</source>
        <translation>没有那个文件或目录</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="484"/>
        <source>Not a directory</source>
        <translation>不是目录</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="485"/>
        <source>Operation not permitted</source>
        <translation>不允许的操作</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="486"/>
        <source>Permission denied</source>
        <translation>权限不够</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="487"/>
        <source>Read-only file system</source>
        <translation>只读文件系统</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="488"/>
        <source>{0} or {1}</source>
        <translation>{0} 或 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="489"/>
        <source>{0}, {1}</source>
        <translation>{0}，{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="155"/>
        <location filename="../../calib_gui/core_notes.py" line="490"/>
        <source>{0}; {1}</source>
        <translation>{0}；{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="493"/>
        <source>touch at {0} {1}</source>
        <translation>在 {0} {1} 处触碰</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="494"/>
        <source>touch here</source>
        <translation>在此触碰</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="495"/>
        <source>touch {0} here</source>
        <translation>在此触碰 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="498"/>
        <source>RWS connection lost ({0})</source>
        <translation>RWS 连接中断（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="499"/>
        <source>RWS error {0}: {1}</source>
        <translation>RWS 错误 {0}：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="500"/>
        <source>RWS refused the login (user/password?)</source>
        <translation>RWS 拒绝登录（用户名/密码？）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="501"/>
        <source>RWS: {0}</source>
        <translation>RWS：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="502"/>
        <source>expected an abb:// URL</source>
        <translation>应为 abb:// 地址</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="503"/>
        <source>expected an ms-robtargets answer, got {0!r}</source>
        <translation>应为 ms-robtargets 应答，收到 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="504"/>
        <source>external axes: expected 6 finite numbers, got {0}</source>
        <translation>外部轴：应为 6 个有限数值，收到 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="505"/>
        <source>is Robot Web Services reachable (WAN port)?</source>
        <translation>Robot Web Services 是否可达（WAN 口）？</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="506"/>
        <source>malformed robtarget answer: {0}</source>
        <translation>robtarget 应答格式错误：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="507"/>
        <source>malformed robtarget: {0}</source>
        <translation>robtarget 格式错误：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="508"/>
        <source>option &apos;coordinate&apos;: use Base, World, Wobj or Tool, got {0!r}</source>
        <translation>选项 coordinate：可用 Base、World、Wobj 或 Tool，输入为 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="509"/>
        <source>orientation: expected 4 finite numbers q1..q4, got {0}</source>
        <translation>姿态：应为 4 个有限数值 q1..q4，收到 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="510"/>
        <source>orientation: quaternion norm is {0:.6f}, not 1</source>
        <translation>姿态：四元数模长为 {0:.6f}，不是 1</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="511"/>
        <source>position: expected 3 finite numbers, got {0}</source>
        <translation>位置：应为 3 个有限数值，收到 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="512"/>
        <source>robtarget answer lacks &apos;{0}&apos;</source>
        <translation>robtarget 应答缺少“{0}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="515"/>
        <location filename="../../calib_gui/core_notes.py" line="626"/>
        <source>internal error: {0}</source>
        <translation>内部错误：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="516"/>
        <source>no answer for {0:g} s (controller hung?)</source>
        <translation>{0:g} s 无应答（控制器死机？）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="517"/>
        <source>no reading within {0:g} s (state {1})</source>
        <translation>{0:g} s 内无读数（状态 {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="518"/>
        <location filename="../../calib_gui/core_notes.py" line="587"/>
        <source>robot URL must not be empty</source>
        <translation>机器人地址不能为空</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="521"/>
        <source>the {0} client library is not installed ({1}); install it with: pip install &apos;basecal[{2}]&apos;</source>
        <translation>未安装 {0} 客户端库（{1}）；安装命令：pip install &apos;basecal[{2}]&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="524"/>
        <source>KUKAVARPROXY closed the connection</source>
        <translation>KUKAVARPROXY 关闭了连接</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="525"/>
        <source>KUKAVARPROXY closed the connection at once</source>
        <translation>KUKAVARPROXY 立即关闭了连接</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="526"/>
        <source>KUKAVARPROXY connection lost ({0})</source>
        <translation>KUKAVARPROXY 连接中断（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="527"/>
        <source>KUKAVARPROXY did not confirm reading {0} (unknown variable or answer to another request)</source>
        <translation>KUKAVARPROXY 未确认读取 {0}（变量未知，或应答属于另一个请求）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="529"/>
        <source>cannot decode the KUKAVARPROXY answer ({0})</source>
        <translation>无法解析 KUKAVARPROXY 应答（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="530"/>
        <source>cannot read field {0!r} (expected NAME number)</source>
        <translation>无法读取字段 {0!r}（应为 名称 数值）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="531"/>
        <source>expected a KRL structure in braces, got {0!r}</source>
        <translation>应为花括号中的 KRL 结构，收到 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="532"/>
        <source>expected a kuka:// URL</source>
        <translation>应为 kuka:// 地址</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="533"/>
        <source>field {0} appears twice</source>
        <translation>字段 {0} 出现了两次</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="534"/>
        <source>is KUKAVARPROXY running on the controller, port 7000 open?</source>
        <translation>控制器上是否运行 KUKAVARPROXY，7000 端口是否开放？</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="535"/>
        <source>no {0} in the pose (fields: {1})</source>
        <translation>位姿中没有 {0}（字段：{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="537"/>
        <source>option &apos;var&apos;: not a KRL variable name: {0!r}</source>
        <translation>选项 var：不是 KRL 变量名：{0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="538"/>
        <source>pose values must be finite</source>
        <translation>位姿数值必须是有限数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="539"/>
        <source>the structure has no fields</source>
        <translation>该结构没有字段</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="540"/>
        <source>{0} is a joint value ({1}), not a pose; read $POS_ACT</source>
        <translation>{0} 是关节值（{1}），不是位姿；请读取 $POS_ACT</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="541"/>
        <source>{0}: {1}</source>
        <translation>{0}：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="544"/>
        <source>cannot connect to port {0} ({1})</source>
        <translation>无法连接端口 {0}（{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="545"/>
        <location filename="../../calib_gui/core_notes.py" line="574"/>
        <source>connection refused on port {0}</source>
        <translation>端口 {0} 拒绝连接</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="546"/>
        <source>no answer on port {0} (timed out; wrong address or firewall?)</source>
        <translation>端口 {0} 无应答（超时；地址错误或被防火墙拦截？）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="547"/>
        <source>unknown host name</source>
        <translation>未知主机名</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="551"/>
        <source>cell &apos;{0}&apos; already exists with {1}={2:g}</source>
        <translation>工作站“{0}”已存在，其 {1}={2:g}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="552"/>
        <source>cell &apos;{0}&apos; has no feature &apos;{1}&apos; (features: {2})</source>
        <translation>工作站“{0}”没有特征“{1}”（特征：{2}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="553"/>
        <source>cell &apos;{0}&apos; has no robot &apos;{1}&apos; (robots: {2})</source>
        <translation>工作站“{0}”没有机器人“{1}”（机器人：{2}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="554"/>
        <source>connection lost (simulated)</source>
        <translation>连接中断（模拟）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="555"/>
        <source>connection refused (simulated)</source>
        <translation>拒绝连接（模拟）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="556"/>
        <source>expected 2 finite joint values (tilt, turn), got {0}</source>
        <translation>应为 2 个有限关节值（tilt, turn），收到 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="557"/>
        <source>expected a sim:// URL</source>
        <translation>应为 sim:// 地址</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="558"/>
        <source>option &apos;robot&apos;: cell &apos;{0}&apos; has robots {1}, not {2!r}</source>
        <translation>选项 robot：工作站“{0}”的机器人为 {1}，没有 {2!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="559"/>
        <source>option &apos;seed&apos;: must be a whole number</source>
        <translation>选项 seed：必须为整数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="560"/>
        <source>option &apos;tol&apos;: must be &gt; 0</source>
        <translation>选项 tol：必须 &gt; 0</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="561"/>
        <source>unknown fault {0!r} (use {1})</source>
        <translation>未知故障 {0!r}（可用：{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="564"/>
        <source>external axis {0} is not in use on this controller</source>
        <translation>该控制器未使用外部轴 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="565"/>
        <source>no external axis &apos;{0}&apos; (the controller reports {1})</source>
        <translation>没有外部轴“{0}”（控制器报告的是 {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="566"/>
        <source>the controller reports no external axes, so there is no &apos;{0}&apos;</source>
        <translation>控制器未报告外部轴，因此没有“{0}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="567"/>
        <source>the controller reports no external axes, so there is no &apos;{0}&apos; (a UR arm has no external axes: type the positioner joints)</source>
        <translation>控制器未报告外部轴，因此没有“{0}”（UR 机械臂没有外部轴：请手动输入变位机关节值）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="570"/>
        <source>RTDE connection lost</source>
        <translation>RTDE 连接中断</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="571"/>
        <source>RTDE read failed ({0})</source>
        <translation>RTDE 读取失败（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="572"/>
        <source>actual_TCP_pose: {0}</source>
        <translation>actual_TCP_pose：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="573"/>
        <source>cannot connect to RTDE port {0} ({1})</source>
        <translation>无法连接 RTDE 端口 {0}（{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="575"/>
        <source>expected 6 finite numbers [x,y,z,rx,ry,rz], got {0}</source>
        <translation>应为 6 个有限数值 [x,y,z,rx,ry,rz]，收到 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="576"/>
        <source>expected a ur:// URL</source>
        <translation>应为 ur:// 地址</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="577"/>
        <source>is the controller on and RTDE reachable?</source>
        <translation>控制器是否开机，RTDE 是否可达？</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="578"/>
        <source>ur-rtde always connects to port {0}; remove &apos;:{1}&apos;</source>
        <translation>ur-rtde 固定连接端口 {0}；请去掉“:{1}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="581"/>
        <source>host name {0!r}: expected one word of visible characters</source>
        <translation>主机名 {0!r}：应为一个由可见字符组成的词</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="582"/>
        <source>missing host name</source>
        <translation>缺少主机名</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="583"/>
        <source>option &apos;{0}&apos;: expected a number, got {1!r}</source>
        <translation>选项 {0}：应为数字，输入为 {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="584"/>
        <source>option &apos;{0}&apos;: expected at most {1} visible characters, got {2!r}</source>
        <translation>选项 {0}：最多 {1} 个可见字符，输入为 {2!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="585"/>
        <source>option &apos;{0}&apos;: must be &gt;= {1:g}, got {2}</source>
        <translation>选项 {0}：必须 &gt;= {1:g}，输入为 {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="586"/>
        <source>port must be a number 0-65535</source>
        <translation>端口必须是 0-65535 的数字</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="588"/>
        <source>unknown controller scheme &apos;{0}&apos; (use {1})</source>
        <translation>未知控制器协议“{0}”（可用 {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="589"/>
        <source>unknown option &apos;{0}&apos; (allowed: {1})</source>
        <translation>未知选项“{0}”（允许：{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="592"/>
        <source>HSES 0x75 instance {0}: expected 52 data bytes, got {1}</source>
        <translation>HSES 0x75 实例 {0}：应为 52 个数据字节，实际 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="593"/>
        <source>HSES 0x75 instance {0}: {1}</source>
        <translation>HSES 0x75 实例 {0}：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="594"/>
        <source>answer has {0} data bytes, its header says {1}</source>
        <translation>应答有 {0} 个数据字节，其报头写的是 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="595"/>
        <source>answer of {0} bytes is shorter than the 32-byte header</source>
        <translation>{0} 字节的应答比 32 字节的报头还短</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="596"/>
        <source>answer to request {0}, expected {1}</source>
        <translation>是对请求 {0} 的应答，应为 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="597"/>
        <source>answer to service 0x{0:02x}, expected 0x{1:02x}</source>
        <translation>是对服务 0x{0:02x} 的应答，应为 0x{1:02x}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="598"/>
        <source>cannot reach UDP port {0} ({1})</source>
        <translation>无法访问 UDP 端口 {0}（{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="599"/>
        <source>controller error: status 0x{0:02x}, added status 0x{1:04x}</source>
        <translation>控制器错误：状态 0x{0:02x}，附加状态 0x{1:04x}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="600"/>
        <source>expected a yaskawa:// URL</source>
        <translation>应为 yaskawa:// 地址</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="601"/>
        <source>expected at least 6 axis values, got {0}</source>
        <translation>应至少有 6 个轴值，收到 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="602"/>
        <source>no HSES server on UDP port {0} (is the High-Speed Ethernet Server function enabled?)</source>
        <translation>UDP 端口 {0} 上没有 HSES 服务（是否已启用高速以太网服务器功能？）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="603"/>
        <source>not a robot-control answer (ACK {0}, division {1})</source>
        <translation>不是机器人控制应答（ACK {0}，division {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="604"/>
        <source>not an HSES answer (starts with {0!r})</source>
        <translation>不是 HSES 应答（以 {0!r} 开头）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="605"/>
        <source>option &apos;ppu&apos; (pulses per deg or mm of each station axis) is required with &apos;station&apos;</source>
        <translation>使用 station 时必须给出选项 ppu（各工位轴每 deg 或每 mm 的脉冲数）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="606"/>
        <source>option &apos;ppu&apos;: 1 to 8 positive numbers</source>
        <translation>选项 ppu：1 到 8 个正数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="607"/>
        <source>option &apos;ppu&apos;: expected numbers separated by commas, got {0!r}</source>
        <translation>选项 ppu：应为逗号分隔的数字，输入为 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="608"/>
        <source>option &apos;{0}&apos;: expected {1}..{2}, got {3!r}</source>
        <translation>选项 {0}：应在 {1}..{2} 之间，输入为 {3!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="609"/>
        <source>robot R{0}: data type {1}, expected 16 (base coordinates)</source>
        <translation>机器人 R{0}：数据类型 {1}，应为 16（基坐标）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="610"/>
        <source>station S{0}: data type {1}, expected 0 (pulses)</source>
        <translation>工位 S{0}：数据类型 {1}，应为 0（脉冲）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="613"/>
        <source>sensor URL must not be empty</source>
        <translation>传感器地址不能为空</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="616"/>
        <source>cannot open ({0})</source>
        <translation>无法打开（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="617"/>
        <source>no reply for {0:g} s (board hung?)</source>
        <translation>{0:g} s 无应答（板卡死机？）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="618"/>
        <source>no such port</source>
        <translation>无此端口</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="619"/>
        <source>no valid line for {0:g} s: received {1} bytes that are not the LaserBuzz protocol, ending {2!r} (wrong baud rate or another device?)</source>
        <translation>{0:g} s 内无有效行：收到 {1} 字节不符合 LaserBuzz 协议，结尾为 {2!r}（波特率错误或接了其他设备？）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="620"/>
        <source>permission denied (add yourself to the dialout group)</source>
        <translation>权限不足（请将当前用户加入 dialout 组）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="621"/>
        <source>port busy (another program has it open?)</source>
        <translation>端口被占用（其他程序已打开？）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="624"/>
        <source>dead_after ({0}) must be &gt;= stale_after ({1})</source>
        <translation>dead_after（{0}）必须 &gt;= stale_after（{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="625"/>
        <source>device lost (unplugged?)</source>
        <translation>设备丢失（已拔出？）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="627"/>
        <source>no HELLO within {0:g} s - wrong device or baud rate?</source>
        <translation>{0:g} s 内未收到 HELLO - 设备或波特率错误？</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="628"/>
        <source>unsupported LaserBuzz protocol version {0} (this program speaks {1})</source>
        <translation>不支持的 LaserBuzz 协议版本 {0}（本程序使用 {1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="629"/>
        <source>{0} must be &gt; 0, got {1!r}</source>
        <translation>{0} 必须 &gt; 0，输入为 {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="632"/>
        <source>ERR needs a numeric code, got {0!r}</source>
        <translation>ERR 需要数字代码，收到 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="633"/>
        <source>LEVEL must be 0-100, got {0}</source>
        <translation>LEVEL 必须为 0-100，收到 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="634"/>
        <source>LEVEL needs an integer, got {0!r}</source>
        <translation>LEVEL 需要整数，收到 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="635"/>
        <source>bad protocol version {0!r} in {1!r}</source>
        <translation>{1!r} 中的协议版本 {0!r} 无效</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="636"/>
        <source>empty line</source>
        <translation>空行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="637"/>
        <source>expected 0 or 1, got {0!r} in {1!r}</source>
        <translation>应为 0 或 1，{1!r} 中为 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="638"/>
        <source>line is {0} bytes, at most {1} allowed</source>
        <translation>该行有 {0} 字节，最多允许 {1} 字节</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="639"/>
        <source>line must not contain a line break: {0!r}</source>
        <translation>行中不得含有换行符：{0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="640"/>
        <source>not a LaserBuzz greeting: {0!r}</source>
        <translation>不是 LaserBuzz 握手：{0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="641"/>
        <source>unknown command {0!r}</source>
        <translation>未知命令 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="642"/>
        <source>unknown message {0!r}</source>
        <translation>未知消息 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="643"/>
        <source>{0} needs an argument 0 or 1</source>
        <translation>{0} 需要参数 0 或 1</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="644"/>
        <source>{0} needs one argument 0 or 1, got {1!r}</source>
        <translation>{0} 需要一个参数 0 或 1，收到 {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="645"/>
        <source>{0} takes no argument, got {1!r}</source>
        <translation>{0} 不带参数，收到 {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="648"/>
        <source>expected a sim:// URL, got {0!r}</source>
        <translation>应为 sim:// 地址，输入为 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="649"/>
        <source>sim option &apos;beam&apos;: expected 0 or 1, got {0!r}</source>
        <translation>模拟选项 beam：应为 0 或 1，输入为 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="650"/>
        <source>sim option &apos;capture&apos;: must be &gt; 0 mm (the offset from which no light arrives), got {0!r}</source>
        <translation>模拟选项 capture：必须 &gt; 0 mm（超过此偏移便收不到光），输入为 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="651"/>
        <source>sim option &apos;fault&apos;: expected one of {0}, got {1!r}</source>
        <translation>模拟选项 fault：应为 {0} 之一，输入为 {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="652"/>
        <source>sim option &apos;fw&apos;: expected 1-32 letters, digits or . _ + -, got {0!r}</source>
        <translation>模拟选项 fw：应为 1-32 个字母、数字或 . _ + -，输入为 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="653"/>
        <source>sim option &apos;tol&apos;: must be &gt; 0</source>
        <translation>模拟选项 tol：必须 &gt; 0</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="654"/>
        <source>sim option {0!r}: expected 3 finite numbers within +-{1:g} mm, got {2!r}</source>
        <translation>模拟选项 {0!r}：应为 ±{1:g} mm 以内的 3 个有限数值，输入为 {2!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="655"/>
        <source>sim option {0!r}: expected 3 numbers, got {1!r}</source>
        <translation>模拟选项 {0!r}：应为 3 个数字，输入为 {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="656"/>
        <source>sim option {0!r}: expected a finite number, got {1!r}</source>
        <translation>模拟选项 {0!r}：应为有限数值，输入为 {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="657"/>
        <source>sim option {0!r}: expected a number, got {1!r}</source>
        <translation>模拟选项 {0!r}：应为数字，输入为 {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="658"/>
        <source>sim option {0!r}: expected x,y,z, got {1!r}</source>
        <translation>模拟选项 {0!r}：应为 x,y,z，输入为 {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="659"/>
        <source>sim option {0!r}: must be &gt;= {1:g}, got {2!r}</source>
        <translation>模拟选项 {0!r}：必须 &gt;= {1:g}，输入为 {2!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="660"/>
        <source>sim option {0!r}: the hole axis direction must not be zero, got {1!r}</source>
        <translation>模拟选项 {0!r}：孔轴方向不能为零，输入为 {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="661"/>
        <source>unknown sim option {0!r}</source>
        <translation>未知模拟选项 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="664"/>
        <source>hole axis direction must not be zero</source>
        <translation>孔轴线方向不能为零</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="667"/>
        <source>capture range must be &gt; 0 mm, got {0!r}</source>
        <translation>捕获范围必须 &gt; 0 mm，输入为 {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="670"/>
        <source>no uncertainty for the circle fit: {0}</source>
        <translation>圆拟合无法给出不确定度：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_rows.py" line="94"/>
        <source>axis &apos;{0}&apos; radius must be a number, got &apos;{1}&apos;</source>
        <translation>轴“{0}”的半径必须是数字，输入为“{1}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_rows.py" line="111"/>
        <source>{0}: size must be a number, got &apos;{1}&apos;</source>
        <translation>{0}：尺寸必须是数字，输入为“{1}”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_rows.py" line="192"/>
        <source>current touches</source>
        <translation>当前触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_rows.py" line="192"/>
        <source>the session&apos;s touches</source>
        <translation>会话中的触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/exporting.py" line="87"/>
        <source>{0}.

The record is in {1}, without controller files. Export again with the controller files (their headers say FAIL)?</source>
        <extracomment>Size of the 3-D picture put into the exported report (OpenGL view only).</extracomment>
        <translation>{0}。

记录已写入 {1}，不含控制器文件。是否再次导出并包含控制器文件（文件头标明 FAIL）？</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/exporting.py" line="89"/>
        <source>Calibration marked FAIL</source>
        <translation>标定判为不合格</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/exporting.py" line="97"/>
        <source>Exported {0} files to {1}, controller files marked FAIL</source>
        <translation>已导出 {0} 个文件到 {1}，控制器文件标明 FAIL</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="119"/>
        <location filename="../../calib_gui/session/document.py" line="110"/>
        <source>track of {0}</source>
        <translation>{0} 的导轨</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/document.py" line="115"/>
        <source>pair {0}-{1}</source>
        <translation>机器人对 {0}-{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="116"/>
        <source>The file&apos;s value is bad ({0}): type a new one (the file is unchanged until you save)</source>
        <translation>文件中的值有误（{0}）：请重新输入（保存前文件不变）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="119"/>
        <source>Missing: type a number in {0} (this touch is left out until then)</source>
        <translation>缺少数值：请输入以 {0} 为单位的数字（在此之前该触点不参与计算）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="120"/>
        <source>Missing: type a number (this touch is left out until then)</source>
        <translation>缺少数值：请输入数字（在此之前该触点不参与计算）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="129"/>
        <source>Not used: this touch is disabled</source>
        <translation>未使用：该触点已禁用</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="131"/>
        <source>Not used: {0}</source>
        <translation>未使用：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="131"/>
        <source>its calibration is not solved</source>
        <translation>其标定尚未求解</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="136"/>
        <source>Residual {0:.3f} {1} = {2:.1f} sigma (touch sigma {3:g} {1}, {4})</source>
        <translation>残差 {0:.3f} {1} = {2:.1f}σ（触点 σ {3:g} {1}，{4}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="139"/>
        <source>Unusually large (&gt; {0:g} sigma): re-check this touch or untick &apos;enabled&apos;</source>
        <translation>异常偏大（&gt; {0:g}σ）：请复核该触点，或取消勾选“启用”</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="142"/>
        <source>Laser-confirmed at {0}</source>
        <translation>激光确认于 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="147"/>
        <source>not testable (the fit follows this touch exactly)</source>
        <translation>无法检验（拟合完全跟随该触点）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="148"/>
        <source>{0:.1f} sigma (normalised)</source>
        <translation>{0:.1f}σ（标准化）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="149"/>
        <source> (approximate: equal leverage assumed)</source>
        <translation>（近似：按等杠杆计算）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="151"/>
        <source>{0} Outlier: {1}{2}</source>
        <translation>{0} 离群点：{1}{2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="153"/>
        <source> once the outliers are left out</source>
        <translation>（去掉离群点后）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="154"/>
        <source>{0} Suspect: {1:.1f} sigma (normalised){2}{3}</source>
        <translation>{0} 可疑：{1:.1f}σ（标准化）{2}{3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="155"/>
        <source>(not flagged as an outlier: about 1 touch in 370 is this far by chance)</source>
        <translation>（未判为离群点：约每 370 个触点中有 1 个会偶然偏离这么远）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="157"/>
        <source>Normalised residual {0:.1f} sigma with the outliers in the fit, {1:.1f} sigma without them: not an outlier itself{2}</source>
        <translation>标准化残差：含离群点拟合时 {0:.1f}σ，去掉离群点后 {1:.1f}σ：本身不是离群点{2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="160"/>
        <source>Normalised residual {0}{1}</source>
        <translation>标准化残差 {0}{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="162"/>
        <source>Leaving it out: the fit cannot be solved ({0})</source>
        <translation>去掉它：拟合无法求解（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="164"/>
        <source>Leaving it out: its influence on the result is not measured ({0})</source>
        <translation>去掉它：其对结果的影响未测定（{0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="166"/>
        <source>Leaving it out {0}</source>
        <translation>去掉它：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="169"/>
        <source>Without it the fit is consistent (p {0:.2g})</source>
        <translation>去掉它后拟合一致（p {0:.2g}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="170"/>
        <source>Without it the fit is still inconsistent (p {0:.2g})</source>
        <translation>去掉它后拟合仍不一致（p {0:.2g}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="171"/>
        <source>Residual {0:.3f} {1} (touch sigma {2:.3g} {1}, {3})</source>
        <translation>残差 {0:.3f} {1}（触点 σ {2:.3g} {1}，{3}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="174"/>
        <source>Left out of the fit: the results are those of the other touches</source>
        <translation>已排除在拟合之外：结果由其余触点求得</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="176"/>
        <source>Re-check this touch</source>
        <translation>请复核该触点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="178"/>
        <source>Re-check this touch, or untick &apos;enabled&apos; to leave it out</source>
        <translation>请复核该触点，或取消勾选“启用”以排除它</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="200"/>
        <source>Read from the robot controller (Record touch); a value typed over a read one counts as typed</source>
        <translation>从机器人控制器读取（记录触点）；手动输入覆盖的值算作手动输入</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="203"/>
        <source>Read from the robot controller: {0}; typed: {1}</source>
        <translation>从机器人控制器读取：{0}；手动输入：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="196"/>
        <source>{0}: {1:.1f} sigma (normalised); see its residual</source>
        <translation>{0}：{1:.1f}σ（标准化）；见其残差</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="198"/>
        <source>Unusually large residual; see its residual</source>
        <translation>残差异常偏大；见其残差</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="71"/>
        <source>&apos;{0}&apos; is not yes/no (use 1/0, true/false, yes/no)</source>
        <extracomment>Without diagnostics, a residual larger than this many touch sigmas is highlighted as unusually large. Marks in the residual cell (never colour alone). ``data(index, SOURCE_ROLE)``: ``&quot;controller&quot;`` (recorded from the robot), ``&quot;typed&quot;`` or the fields read (``&quot;controller: master&quot;``: :func:`core.model.provenance.source_text`); the mark beside its row number.</extracomment>
        <translation>“{0}”不是是/否（可用 1/0、true/false、yes/no）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="78"/>
        <source>&apos;{0}&apos; is not an alignment (use laser or visual; &apos;l&apos; or &apos;v&apos; is enough)</source>
        <translation>“{0}”不是对准方式（可用 laser 或 visual；输入 l 或 v 即可）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="106"/>
        <source>Type a number: decimal comma and − are accepted; Delete clears</source>
        <extracomment>Header tooltips by column kind.</extracomment>
        <translation>输入数字：可用小数逗号和 −；Delete 清除</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="107"/>
        <source>A name for the touch (free text)</source>
        <translation>触点名称（任意文字）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="108"/>
        <source>laser (confirmed by the sensor) or visual; type l or v</source>
        <translation>laser（由传感器确认）或 visual；输入 l 或 v</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="109"/>
        <source>Untick to leave the touch out of the fit (Space toggles)</source>
        <translation>取消勾选则该触点不参与拟合（空格键切换）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="110"/>
        <source>Distance between the touch and the fitted model</source>
        <translation>触点与拟合模型之间的距离</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/point_tables.py" line="149"/>
        <source> (in {0})</source>
        <extracomment>The roles :meth:`PointTableModel.data` answers (as ints: a paint asks thousands of times). A cell&apos;s flags by (editable, a check box).</extracomment>
        <translation>（单位 {0}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="335"/>
        <location filename="../../calib_gui/models/paste.py" line="128"/>
        <source>line {0}: {1}</source>
        <translation>第 {0} 行：{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="98"/>
        <source>{0} from {1}</source>
        <translation>{0} 取自 {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="130"/>
        <source>line {0}: &apos;{1}&apos; is not a pose like the first line</source>
        <translation>第 {0} 行：“{1}”不是与第一行相同格式的位姿</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="143"/>
        <location filename="../../calib_gui/models/paste.py" line="171"/>
        <location filename="../../calib_gui/models/paste.py" line="179"/>
        <source>Paste refused, nothing was changed: {0}</source>
        <translation>拒绝粘贴，未作任何修改：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="158"/>
        <source>{0} columns pasted, but only {1} fit from &apos;{2}&apos; ({3})</source>
        <translation>粘贴了 {0} 列，但从“{2}”起只能放下 {1} 列（{3}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="166"/>
        <source>row {0}, {1}: {2}</source>
        <translation>第 {0} 行，{1}：{2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="170"/>
        <source> (and {0} more)</source>
        <translation>（另有 {0} 处）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="183"/>
        <source>Pasted X Y Z of {0} poses</source>
        <translation>已粘贴 {0} 个位姿的 X Y Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="183"/>
        <source>Pasted X Y Z of 1 pose</source>
        <translation>已粘贴 1 个位姿的 X Y Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="200"/>
        <source>Paste {0} rows</source>
        <translation>粘贴 {0} 行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="200"/>
        <source>Paste 1 row</source>
        <translation>粘贴 1 行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/scheduler.py" line="154"/>
        <source>diagnostics failed: {0}</source>
        <extracomment>Three solves in a row slower than this (ms) move later solves off the GUI thread. Diagnostics are computed this long (ms) after the last new result (one per pause in typing). Sessions with more touches than this are solved on a worker thread from the start. Leave-one-out variant of the live diagnostics (see :func:`core.analysis.diagnostics.diagnose`).</extracomment>
        <translation>诊断失败：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/report_pdf.py" line="99"/>
        <source>{0}: Qt wrote no PDF (is the folder writable?)</source>
        <translation>{0}：Qt 未写出 PDF（文件夹是否可写？）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="48"/>
        <source>no error</source>
        <extracomment>Delay between the last edit and the recovery copy (ms). Sessions with more touches than this are written on a worker thread. Why a recovery slot&apos;s lock file could not be taken (``QLockFile.error()``), for the message.</extracomment>
        <translation>没有错误</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="49"/>
        <source>another BaseCal window holds it</source>
        <translation>另一个 BaseCal 窗口正在使用它</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="50"/>
        <source>no permission to create the lock file</source>
        <translation>没有创建锁文件的权限</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="51"/>
        <source>unknown error</source>
        <translation>未知错误</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="76"/>
        <source>{0}: cannot open for writing ({1})</source>
        <extracomment>Permissions of the recovery folder and of the files in it.</extracomment>
        <translation>{0}：无法打开以写入（{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="81"/>
        <location filename="../../calib_gui/session/autosave.py" line="84"/>
        <source>{0}: cannot write ({1})</source>
        <translation>{0}：无法写入（{1}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="107"/>
        <source>{0}: cannot lock recovery slot {1} ({2})</source>
        <translation>{0}：无法锁定恢复槽 {1}（{2}）</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="322"/>
        <source>Recovery copy could not be written: {0}</source>
        <translation>无法写入恢复副本：{0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/point_advice.py" line="65"/>
        <source>A new row for that point: jog both robots to it and type what their pendants read</source>
        <translation>为该点新建一行：将两台机器人点动到该点，并输入其示教器的读数</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="59"/>
        <source>Add a point near ({0})</source>
        <translation>在 ({0}) 附近添加一个点</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/alignment.py" line="114"/>
        <source>Laser aligned - F9 records {0}</source>
        <translation>激光已对准 - 按 F9 记录 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/alignment.py" line="114"/>
        <source>the selected row</source>
        <translation>所选行</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/alignment.py" line="118"/>
        <source>Laser aligned - select a touch row to record it</source>
        <translation>激光已对准 - 请选择一个触点行以记录</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/alignment.py" line="123"/>
        <source>Laser-confirm {0}</source>
        <translation>激光确认 {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/alignment.py" line="124"/>
        <source>{0}: laser alignment recorded at {1}</source>
        <translation>{0}：已于 {1} 记录激光对准</translation>
    </message>
</context>
</TS>
