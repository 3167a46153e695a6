<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name></name>
    <message>
        <location filename="../../calib_gui/app.py" line="102"/>
        <source>Unexpected error</source>
        <extracomment>What --tab shows first: a tab&apos;s index (&quot;guided&quot;: the Positioner tab in guided mode). Title of the dialog that shows a bug&apos;s traceback (BaseCal keeps running).</extracomment>
        <translation>Unexpected error</translation>
    </message>
    <message>
        <location filename="../../calib_gui/app.py" line="104"/>
        <source>BaseCal keeps running; your session is unchanged.</source>
        <translation>BaseCal keeps running; your session is unchanged.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/app.py" line="105"/>
        <source>Details are in {0}.</source>
        <translation>Details are in {0}.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="60"/>
        <source>Export results into</source>
        <extracomment>Folder under the session&apos;s folder that Export writes into (unless another was chosen).</extracomment>
        <translation>Export results into</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="89"/>
        <source>Export failed: nothing solved ({0})</source>
        <translation>Export failed: nothing solved ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="143"/>
        <location filename="../../calib_gui/dialogs/export.py" line="94"/>
        <source>Export failed: {0}</source>
        <translation>Export failed: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="69"/>
        <source>Compare with controller backup</source>
        <extracomment>Table columns of the comparison.</extracomment>
        <translation>Compare with controller backup</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="74"/>
        <source>{n} frames compared, {m} moved beyond 2 sigma. Nothing is written until you export.</source>
        <translation>{n} frames compared, {m} moved beyond 2 sigma. Nothing is written until you export.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="91"/>
        <source>Export with patched backup</source>
        <translation>Export with patched backup</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="101"/>
        <source>Controller backup files (or cancel to pick a folder)</source>
        <translation>Controller backup files (or cancel to pick a folder)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="106"/>
        <source>Controller backup folder</source>
        <translation>Controller backup folder</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="123"/>
        <source>Compare failed: nothing solved ({0})</source>
        <translation>Compare failed: nothing solved ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="128"/>
        <source>Compare failed: {0}</source>
        <translation>Compare failed: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="129"/>
        <source>Controller backup</source>
        <translation>Controller backup</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="144"/>
        <location filename="../../calib_gui/dialogs/export.py" line="95"/>
        <location filename="../../calib_gui/window/exporting.py" line="95"/>
        <source>Export failed</source>
        <translation>Export failed</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/backup_compare.py" line="147"/>
        <source>Exported {0} files to {1}, {2} of them patched backup files and diffs</source>
        <translation>Exported {0} files to {1}, {2} of them patched backup files and diffs</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="98"/>
        <source>Exported {0} files to {1}</source>
        <translation>Exported {0} files to {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="98"/>
        <source>Exported {0} file to {1}</source>
        <translation>Exported {0} file to {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="100"/>
        <source>(with {0} error(s))</source>
        <translation>(with {0} error(s))</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="117"/>
        <source>Export written</source>
        <translation>Export written</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="121"/>
        <source>{0} files written into the new folder:</source>
        <translation>{0} files written into the new folder:</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="121"/>
        <source>1 file written into the new folder:</source>
        <translation>1 file written into the new folder:</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="141"/>
        <source>The results had {0} error(s): see the report.</source>
        <translation>The results had {0} error(s): see the report.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="149"/>
        <source>&amp;Open folder</source>
        <translation>&amp;Open folder</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/export.py" line="151"/>
        <source>Show the new folder in the desktop&apos;s file manager</source>
        <translation>Show the new folder in the desktop&apos;s file manager</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="36"/>
        <source>&amp;README (getting started)</source>
        <extracomment>The repository&apos;s documentation (README at the top, the rest under docs/).</extracomment>
        <translation>&amp;README (getting started)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="37"/>
        <source>&amp;Session file format</source>
        <translation>&amp;Session file format</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="38"/>
        <source>&amp;Controllers (frames into robot programs)</source>
        <translation>&amp;Controllers (frames into robot programs)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="39"/>
        <source>Robot &amp;connections</source>
        <translation>Robot &amp;connections</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="41"/>
        <source>No licence chosen yet: the project&apos;s pyproject.toml names none, so no rights beyond reading the source are granted so far.</source>
        <translation>No licence chosen yet: the project&apos;s pyproject.toml names none, so no rights beyond reading the source are granted so far.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="86"/>
        <source>(in the current tab)</source>
        <translation>(in the current tab)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="96"/>
        <source>Keyboard shortcuts</source>
        <translation>Keyboard shortcuts</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="100"/>
        <source>Action</source>
        <translation>Action</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="100"/>
        <source>Keys</source>
        <translation>Keys</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="100"/>
        <source>Menu</source>
        <translation>Menu</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="111"/>
        <source>Read from the window&apos;s own actions: this list is always current.</source>
        <translation>Read from the window&apos;s own actions: this list is always current.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="120"/>
        <source>&lt;p&gt;Base-frame calibration of coordinated multi-robot cells: positioner axes from touches at known joint angles, robot pairs from common points, the cell network.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Base-frame calibration of coordinated multi-robot cells: positioner axes from touches at known joint angles, robot pairs from common points, the cell network.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="135"/>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="137"/>
        <source>&amp;Keyboard shortcuts…</source>
        <translation>&amp;Keyboard shortcuts…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="139"/>
        <source>Every keyboard shortcut of this window</source>
        <translation>Every keyboard shortcut of this window</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="148"/>
        <source>not installed with this copy: {0}</source>
        <translation>not installed with this copy: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="152"/>
        <source>Cannot open {0}</source>
        <translation>Cannot open {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="157"/>
        <source>&amp;About BaseCal</source>
        <translation>&amp;About BaseCal</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/help.py" line="166"/>
        <source>About BaseCal</source>
        <translation>About BaseCal</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="30"/>
        <source>BaseCal sessions (*.yaml *.yml);;All files (*)</source>
        <translation>BaseCal sessions (*.yaml *.yml);;All files (*)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="31"/>
        <source>Point files (*.csv *.txt);;All files (*)</source>
        <translation>Point files (*.csv *.txt);;All files (*)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="32"/>
        <source>BaseCal sessions (*.yaml *.yml);;Point files (*.csv *.txt);;All files (*)</source>
        <translation>BaseCal sessions (*.yaml *.yml);;Point files (*.csv *.txt);;All files (*)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="158"/>
        <source>&amp;Positioner</source>
        <translation>&amp;Positioner</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="159"/>
        <source>M&amp;ulti-robot</source>
        <translation>M&amp;ulti-robot</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="160"/>
        <source>&amp;Cell</source>
        <translation>&amp;Cell</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="261"/>
        <source>Language</source>
        <translation>Language</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="261"/>
        <source>Start BaseCal again now, in {0}? The session file is opened again; unsaved changes are asked about first.</source>
        <translation>Start BaseCal again now, in {0}? The session file is opened again; unsaved changes are asked about first.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="275"/>
        <source>Could not start BaseCal again: start it yourself to use the new language</source>
        <translation>Could not start BaseCal again: start it yourself to use the new language</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/docks.py" line="34"/>
        <source>3D view</source>
        <translation>3D view</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/docks.py" line="46"/>
        <source>3D view unavailable: {0}</source>
        <translation>3D view unavailable: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="44"/>
        <source>&amp;New</source>
        <translation>&amp;New</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="44"/>
        <source>Start a new session</source>
        <translation>Start a new session</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="45"/>
        <source>&amp;Open…</source>
        <translation>&amp;Open…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="45"/>
        <source>Open a session file</source>
        <translation>Open a session file</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="46"/>
        <source>&amp;Save</source>
        <translation>&amp;Save</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="46"/>
        <source>Save the session</source>
        <translation>Save the session</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="47"/>
        <source>Save &amp;As…</source>
        <translation>Save &amp;As…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="47"/>
        <source>Save under a new name</source>
        <translation>Save under a new name</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="48"/>
        <source>&amp;Import points (CSV)…</source>
        <translation>&amp;Import points (CSV)…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="49"/>
        <source>Append touches from a CSV file to the current axis table</source>
        <translation>Append touches from a CSV file to the current axis table</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="50"/>
        <source>&amp;Export</source>
        <translation>&amp;Export</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="51"/>
        <source>Write the results bundle (YAML, JSON, CSV, snippets, report) into a new folder under the session&apos;s exports folder, no questions asked</source>
        <translation>Write the results bundle (YAML, JSON, CSV, snippets, report) into a new folder under the session&apos;s exports folder, no questions asked</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="53"/>
        <source>Export &amp;To…</source>
        <translation>Export &amp;To…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="54"/>
        <source>Choose the export folder (remembered for this session), then export</source>
        <translation>Choose the export folder (remembered for this session), then export</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="55"/>
        <source>Compare with controller &amp;backup…</source>
        <translation>Compare with controller &amp;backup…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="56"/>
        <source>Read a controller backup, show its frames next to the new calibration, and export with patched copies of the backup</source>
        <translation>Read a controller backup, show its frames next to the new calibration, and export with patched copies of the backup</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="58"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="58"/>
        <source>Close BaseCal</source>
        <translation>Close BaseCal</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="62"/>
        <source>&amp;Undo</source>
        <translation>&amp;Undo</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="64"/>
        <source>&amp;Redo</source>
        <translation>&amp;Redo</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="66"/>
        <source>&amp;Record touch from the robot</source>
        <translation>&amp;Record touch from the robot</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="67"/>
        <source>Read the TCP and the positioner&apos;s joints from the controller into the selected row, then go to the next row</source>
        <translation>Read the TCP and the positioner&apos;s joints from the controller into the selected row, then go to the next row</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="71"/>
        <source>Add row	Ctrl++</source>
        <translation>Add row	Ctrl++</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="72"/>
        <source>Remove rows	Ctrl+-</source>
        <translation>Remove rows	Ctrl+-</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="76"/>
        <source>Frame &amp;all (3D view)</source>
        <translation>Frame &amp;all (3D view)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="77"/>
        <source>Show the whole cell; the view follows the work again after the camera was moved</source>
        <translation>Show the whole cell; the view follows the work again after the camera was moved</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="78"/>
        <source>&amp;Frame the active positioner or pair</source>
        <translation>&amp;Frame the active positioner or pair</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="79"/>
        <source>Frame what the current tab works on (done after every change unless the camera was moved)</source>
        <translation>Frame what the current tab works on (done after every change unless the camera was moved)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="83"/>
        <source>Label every touch in the 3D view</source>
        <translation>Label every touch in the 3D view</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="85"/>
        <source>Off: touch labels are drawn only when there are few (they hide each other)</source>
        <translation>Off: touch labels are drawn only when there are few (they hide each other)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="122"/>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="124"/>
        <source>Open &amp;Recent</source>
        <translation>Open &amp;Recent</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="130"/>
        <source>&amp;Edit</source>
        <translation>&amp;Edit</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="133"/>
        <source>Ce&amp;ll</source>
        <translation>Ce&amp;ll</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="138"/>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="105"/>
        <source>&amp;Language (applies at next start)</source>
        <translation>&amp;Language (applies at next start)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="151"/>
        <source>Main</source>
        <translation>Main</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="155"/>
        <source> Con&amp;vention </source>
        <translation> Con&amp;vention </translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="160"/>
        <source>name for the record</source>
        <translation>name for the record</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="161"/>
        <source>Operator: written into every export (results and report); remembered</source>
        <translation>Operator: written into every export (results and report); remembered</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/menus.py" line="164"/>
        <source> Op&amp;erator </source>
        <translation> Op&amp;erator </translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="247"/>
        <source>Untitled</source>
        <translation>Untitled</translation>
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
        <translation>3D view not updated: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="257"/>
        <source>Language: {0}. It applies when BaseCal is started again.</source>
        <translation>Language: {0}. It applies when BaseCal is started again.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="56"/>
        <source>the new session</source>
        <translation>the new session</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="58"/>
        <source>Unsaved changes</source>
        <translation>Unsaved changes</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="58"/>
        <source>Save the changes to {0}?</source>
        <translation>Save the changes to {0}?</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="70"/>
        <source>Open session</source>
        <translation>Open session</translation>
    </message>
    <message>
        <location filename="../../calib_gui/main_window.py" line="137"/>
        <location filename="../../calib_gui/window/files.py" line="86"/>
        <source>Cannot open</source>
        <extracomment>First start: this share of the screen&apos;s available area, at most MAX_FIRST_SIZE. How long a status-bar message stays (ms).</extracomment>
        <translation>Cannot open</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="99"/>
        <source>Save session as</source>
        <translation>Save session as</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="23"/>
        <source>File changed on disk</source>
        <translation>File changed on disk</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="24"/>
        <source>{0} was changed on disk since it was opened here (by another window or program).

Reload it (your unsaved changes here are lost), save yours under another name, or overwrite it (the other changes are lost)?</source>
        <translation>{0} was changed on disk since it was opened here (by another window or program).

Reload it (your unsaved changes here are lost), save yours under another name, or overwrite it (the other changes are lost)?</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="27"/>
        <source>Reload</source>
        <translation>Reload</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="28"/>
        <source>Save As…</source>
        <translation>Save As…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="29"/>
        <source>Overwrite</source>
        <translation>Overwrite</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="47"/>
        <location filename="../../calib_gui/window/files.py" line="112"/>
        <source>Save failed: {0}</source>
        <translation>Save failed: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/changed_on_disk.py" line="50"/>
        <source>Not saved: {0} changed on disk</source>
        <translation>Not saved: {0} changed on disk</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="113"/>
        <source>Save failed</source>
        <translation>Save failed</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="113"/>
        <source>{0}

Nothing was lost: the session is still open, and the old file is unchanged.</source>
        <translation>{0}

Nothing was lost: the session is still open, and the old file is unchanged.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="120"/>
        <source>Import points</source>
        <translation>Import points</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="132"/>
        <source>Add a positioner first: points are imported into an axis table</source>
        <translation>Add a positioner first: points are imported into an axis table</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/files.py" line="138"/>
        <source>Cannot import points</source>
        <translation>Cannot import points</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="75"/>
        <source>Copy all frames</source>
        <extracomment>The 4x4&apos;s font is this much smaller than the panel&apos;s [pt].</extracomment>
        <translation>Copy all frames</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="75"/>
        <source>Every frame, one pose per line, in the chosen convention</source>
        <translation>Every frame, one pose per line, in the chosen convention</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="76"/>
        <location filename="../../calib_gui/panels/pair_results.py" line="74"/>
        <source>Copy 4x4</source>
        <translation>Copy 4x4</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="76"/>
        <source>The selected frame as 4 tab-separated lines</source>
        <translation>The selected frame as 4 tab-separated lines</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="91"/>
        <source>Every base frame in the world ({0}&apos;s base)</source>
        <translation>Every base frame in the world ({0}&apos;s base)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="91"/>
        <source>No world frame: add a robot</source>
        <translation>No world frame: add a robot</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="96"/>
        <location filename="../../calib_gui/panels/results.py" line="121"/>
        <source>Frame</source>
        <translation>Frame</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="96"/>
        <source>Kind</source>
        <translation>Kind</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="96"/>
        <source>sigma pos [{0}]</source>
        <translation>sigma pos [{0}]</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="96"/>
        <source>sigma rot [{0}]</source>
        <translation>sigma rot [{0}]</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="104"/>
        <source>positioner (axis 1)</source>
        <translation>positioner (axis 1)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="104"/>
        <source>robot base</source>
        <translation>robot base</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/cell_results.py" line="109"/>
        <source>1-sigma of the frame origin in the world</source>
        <translation>1-sigma of the frame origin in the world</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/cell.py" line="51"/>
        <source>Coordinated motion: a plate point in every robot&apos;s base</source>
        <extracomment>Narrower than this (px), the frames table gets the tab&apos;s full width (its columns need ~800 px beside a ~420 px graph): at 1280x800 and 1366x768 with the 3D dock open the tab is ~940 px wide.</extracomment>
        <translation>Coordinated motion: a plate point in every robot&apos;s base</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/cell.py" line="55"/>
        <source>Cell graph</source>
        <translation>Cell graph</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="31"/>
        <source>in bad loop</source>
        <extracomment>Edge status -&gt; (colour, pen style, width, text shown after the label).</extracomment>
        <translation>in bad loop</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="32"/>
        <source>SUSPECT</source>
        <translation>SUSPECT</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="257"/>
        <location filename="../../calib_gui/views/cell_graph.py" line="33"/>
        <source>not solved</source>
        <translation>not solved</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="39"/>
        <source>{0}: consistent: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f})</source>
        <extracomment>Loop consistency -&gt; (symbol + word, colour). The core&apos;s loop lines (core.present.cell_graph.LOOP_TEXTS), listed for the translation tools; a test checks them.</extracomment>
        <translation>{0}: consistent: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="40"/>
        <source>{0}: consistent: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f}); suspect: {7}</source>
        <translation>{0}: consistent: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f}); suspect: {7}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="42"/>
        <source>{0}: INCONSISTENT: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f})</source>
        <translation>{0}: INCONSISTENT: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="43"/>
        <source>{0}: INCONSISTENT: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f}); suspect: {7}</source>
        <translation>{0}: INCONSISTENT: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f}); suspect: {7}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="118"/>
        <source>world</source>
        <extracomment>Height (px) of the word beside a node (&quot;world&quot;, &quot;unknown base&quot;). Half the height of a positioner&apos;s box (a robot&apos;s circle has radius NODE_R). Largest ratio of the robots&apos; ellipse&apos;s height to its width: a tall, narrow canvas (the Cell tab at 1920x1080, ~445x700 px) draws the graph centred at this ratio rather than stretched to the canvas. A wide canvas keeps its width: the edge labels are horizontal text and use it. Length unit of the residuals written on the edges (the session&apos;s).</extracomment>
        <translation>world</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="118"/>
        <source>unknown base</source>
        <translation>unknown base</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="161"/>
        <source>measured</source>
        <translation>measured</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="241"/>
        <source>No cell solved yet</source>
        <translation>No cell solved yet</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="298"/>
        <source>The robot whose base is the world; changing it re-expresses every frame (no refit).
A robot whose base is not known yet can be chosen too: the cell is solved again.</source>
        <translation>The robot whose base is the world; changing it re-expresses every frame (no refit).
A robot whose base is not known yet can be chosen too: the cell is solved again.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="307"/>
        <source>&amp;World:</source>
        <translation>&amp;World:</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="315"/>
        <source>Loop closures:</source>
        <translation>Loop closures:</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="337"/>
        <source>{0} (base unknown)</source>
        <translation>{0} (base unknown)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="352"/>
        <source>– no loop: the pairs form a tree (composed as in the paper)</source>
        <translation>– no loop: the pairs form a tree (composed as in the paper)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="355"/>
        <source>{0} loop(s), {1} inconsistent.</source>
        <translation>{0} loop(s), {1} inconsistent.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/cell_graph.py" line="357"/>
        <source>Unknown base: {0}.</source>
        <translation>Unknown base: {0}.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/projections.py" line="32"/>
        <source>top</source>
        <translation>top</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/projections.py" line="32"/>
        <source>front</source>
        <translation>front</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/projections.py" line="32"/>
        <source>side</source>
        <translation>side</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/gl_support.py" line="41"/>
        <source>OpenGL disabled (BASECAL_NO_GL=1): showing 2-D projections</source>
        <translation>OpenGL disabled (BASECAL_NO_GL=1): showing 2-D projections</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/gl_support.py" line="44"/>
        <source>OpenGL unavailable ({0} platform): showing 2-D projections</source>
        <translation>OpenGL unavailable ({0} platform): showing 2-D projections</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/gl_support.py" line="64"/>
        <source>OpenGL unavailable (PyOpenGL: {0}): showing 2-D projections</source>
        <translation>OpenGL unavailable (PyOpenGL: {0}): showing 2-D projections</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/gl_support.py" line="67"/>
        <source>OpenGL unavailable (no OpenGL context could be created): showing 2-D projections</source>
        <translation>OpenGL unavailable (no OpenGL context could be created): showing 2-D projections</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/gl_support.py" line="73"/>
        <source>OpenGL unavailable (the OpenGL context cannot be made current): showing 2-D projections</source>
        <translation>OpenGL unavailable (the OpenGL context cannot be made current): showing 2-D projections</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/view3d.py" line="165"/>
        <source>touch labels: the first {0} drawn, {1} more hidden (too many to place)</source>
        <extracomment>More labelled touches than this and touch labels are left out unless asked for (they hide each other). Even with every touch labelled, at most this many touch labels are drawn (the rest are counted in the notes): placing them without overlap grows with their number, and thousands could never be read anyway. Scenes of sessions with more touches than this are built on a worker thread (see show_results). Pause (ms) between the projections of a scene drawn in steps: a real timer, so that timers already due (and input) run in between, not only the paint (a 0-ms one ran before them). Room around what is framed (the active positioner or pair): its box grows by this factor. Touch labels: None = only when there are few (see set_point_labels).</extracomment>
        <translation>touch labels: the first {0} drawn, {1} more hidden (too many to place)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/view3d.py" line="168"/>
        <source>touch labels hidden ({0} touches): View &gt; Label every touch</source>
        <translation>touch labels hidden ({0} touches): View &gt; Label every touch</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/view3d.py" line="403"/>
        <location filename="../../calib_gui/views/view3d.py" line="409"/>
        <source>labels left out where they would overlap: </source>
        <translation>labels left out where they would overlap: </translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="17"/>
        <source>positioner &apos;{0}&apos; is drawn in robot &apos;{1}&apos;&apos;s base: &apos;{1}&apos; is not placed in the world &apos;{2}&apos;</source>
        <extracomment>The templates of the notes (and label texts) the core&apos;s scene builder writes (:class:`core.note.Note`), listed so that the translation tools collect them; a test checks the list against the notes of the sample scenes.</extracomment>
        <translation>positioner &apos;{0}&apos; is drawn in robot &apos;{1}&apos;&apos;s base: &apos;{1}&apos; is not placed in the world &apos;{2}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="18"/>
        <source>pair {0} is drawn in robot &apos;{1}&apos;&apos;s base: &apos;{1}&apos; is not placed in the world &apos;{2}&apos;</source>
        <translation>pair {0} is drawn in robot &apos;{1}&apos;&apos;s base: &apos;{1}&apos; is not placed in the world &apos;{2}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="19"/>
        <source>positioner &apos;{0}&apos; is not solved: its touches are drawn unfitted</source>
        <translation>positioner &apos;{0}&apos; is not solved: its touches are drawn unfitted</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="20"/>
        <source>pair {0} is not solved: its touches are drawn unfitted</source>
        <translation>pair {0} is not solved: its touches are drawn unfitted</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="21"/>
        <source>uncertainty cones: half angle = {0:g} x the 1-sigma of each axis direction</source>
        <translation>uncertainty cones: half angle = {0:g} x the 1-sigma of each axis direction</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="22"/>
        <source>robot &apos;{0}&apos; is not placed in the world: its base is not drawn</source>
        <translation>robot &apos;{0}&apos; is not placed in the world: its base is not drawn</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="23"/>
        <source>world=False: each positioner is drawn in its measuring robot&apos;s base, each pair in its master&apos;s base</source>
        <translation>world=False: each positioner is drawn in its measuring robot&apos;s base, each pair in its master&apos;s base</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="24"/>
        <source>violet target ({0}): {1}</source>
        <translation>violet target ({0}): {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="27"/>
        <source>{0} (sigma {1}, cone x{2:g})</source>
        <translation>{0} (sigma {1}, cone x{2:g})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="75"/>
        <source>Frame: {0}&apos;s base</source>
        <translation>Frame: {0}&apos;s base</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="75"/>
        <source>Frame: each robot&apos;s own base</source>
        <translation>Frame: each robot&apos;s own base</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/drawing.py" line="76"/>
        <source>Points: green = residual 0, red = {0:g} sigma or more; hollow grey = disabled</source>
        <translation>Points: green = residual 0, red = {0:g} sigma or more; hollow grey = disabled</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="76"/>
        <source>New session</source>
        <extracomment>How long after a file read in the background appears its solve starts (ms): the window paints it first.</extracomment>
        <translation>New session</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="90"/>
        <source>Opening {0}…</source>
        <translation>Opening {0}…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="94"/>
        <location filename="../../calib_gui/session/files.py" line="113"/>
        <source>Opened {0}</source>
        <translation>Opened {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="105"/>
        <source>{0}: cannot open: {1}</source>
        <translation>{0}: cannot open: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="136"/>
        <source>Saved {0}</source>
        <translation>Saved {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="152"/>
        <source>Import {0} points from {1}</source>
        <translation>Import {0} points from {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/files.py" line="153"/>
        <source>Imported {0} touches from {1} into {2} / {3}</source>
        <translation>Imported {0} touches from {1} into {2} / {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="37"/>
        <source>4 angles over 90 deg (paper)</source>
        <translation>4 angles over 90 deg (paper)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="38"/>
        <source>6 over 150 / 300 deg</source>
        <translation>6 over 150 / 300 deg</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="39"/>
        <source>paper P1..P4</source>
        <translation>paper P1..P4</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="39"/>
        <source>cube corners</source>
        <translation>cube corners</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="66"/>
        <source>Plan touches</source>
        <translation>Plan touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="143"/>
        <source>Create the selected plan&apos;s rows in {0}&apos;s tables, with their joint values (one undo step),
and guide the touches one by one</source>
        <translation>Create the selected plan&apos;s rows in {0}&apos;s tables, with their joint values (one undo step),
and guide the touches one by one</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="145"/>
        <source>Add a positioner first: the plan&apos;s rows go in its tables</source>
        <translation>Add a positioner first: the plan&apos;s rows go in its tables</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="160"/>
        <source>This plan cannot be used: {0}</source>
        <translation>This plan cannot be used: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="160"/>
        <source>select a plan first</source>
        <translation>select a plan first</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="48"/>
        <source>Cell and touch noise</source>
        <translation>Cell and touch noise</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="51"/>
        <source>1-sigma of one touch (laser ~0.1 mm, by eye ~0.3 mm)</source>
        <translation>1-sigma of one touch (laser ~0.1 mm, by eye ~0.3 mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="52"/>
        <source>Touch sigma</source>
        <translation>Touch sigma</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="56"/>
        <location filename="../../calib_gui/panels/results.py" line="53"/>
        <location filename="../../calib_gui/panels/results.py" line="137"/>
        <source>Link length</source>
        <translation>Link length</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="58"/>
        <source>Feature radius ({0})</source>
        <translation>Feature radius ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="60"/>
        <source>Geometry</source>
        <translation>Geometry</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="97"/>
        <location filename="../../calib_gui/panels/robot_training.py" line="49"/>
        <source>Positioner</source>
        <translation>Positioner</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="71"/>
        <source>Plans (joint values in deg: -30,0,30,60 or -30..60:4; radius optional)</source>
        <translation>Plans (joint values in deg: -30,0,30,60 or -30..60:4; radius optional)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="73"/>
        <source>{0} angles</source>
        <translation>{0} angles</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="79"/>
        <source>Add plan</source>
        <translation>Add plan</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="80"/>
        <source>Remove plan</source>
        <translation>Remove plan</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="81"/>
        <source>&amp;Use this plan</source>
        <translation>&amp;Use this plan</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="92"/>
        <source>Predicted 1-sigma (best in green)</source>
        <translation>Predicted 1-sigma (best in green)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="102"/>
        <source>Robot pairs</source>
        <translation>Robot pairs</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="109"/>
        <source>Point patterns both robots touch: paper, box, plane or line; size in mm</source>
        <translation>Point patterns both robots touch: paper, box, plane or line; size in mm</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="73"/>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="110"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="60"/>
        <source>{0} as solved ({1} axes)</source>
        <translation>{0} as solved ({1} axes)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="110"/>
        <source>Pattern</source>
        <translation>Pattern</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="110"/>
        <source>Size (mm)</source>
        <translation>Size (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="114"/>
        <source>Sigma per pendant</source>
        <translation>Sigma per pendant</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan.py" line="182"/>
        <source>Plan touches — {0}</source>
        <translation>Plan touches — {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/recovery.py" line="21"/>
        <source>an unsaved session</source>
        <translation>an unsaved session</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/recovery.py" line="22"/>
        <source>Restore unsaved changes?</source>
        <translation>Restore unsaved changes?</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/recovery.py" line="23"/>
        <source>BaseCal did not close properly. Restore the unsaved changes to {0} (recovery copy of {1})?</source>
        <translation>BaseCal did not close properly. Restore the unsaved changes to {0} (recovery copy of {1})?</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/recovery.py" line="31"/>
        <source>Recovery copy unreadable: {0}</source>
        <translation>Recovery copy unreadable: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/recovery.py" line="37"/>
        <source>Restored unsaved changes from {0}: save them to keep them</source>
        <translation>Restored unsaved changes from {0}: save them to keep them</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="42"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="108"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="178"/>
        <location filename="../../calib_gui/panels/diagnostics.py" line="48"/>
        <location filename="../../calib_gui/panels/diagnostics.py" line="51"/>
        <source>Label</source>
        <translation>Label</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="45"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="113"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="180"/>
        <source>Alignment</source>
        <translation>Alignment</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="45"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="113"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="180"/>
        <source>Enabled</source>
        <translation>Enabled</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="46"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="114"/>
        <location filename="../../calib_gui/models/touch_tables.py" line="181"/>
        <location filename="../../calib_gui/panels/diagnostics.py" line="48"/>
        <source>Residual</source>
        <translation>Residual</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="79"/>
        <source>moves the {0} axis {1:.2f} {2} across and turns the axes up to {3:.3f} {4}</source>
        <translation>moves the {0} axis {1:.2f} {2} across and turns the axes up to {3:.3f} {4}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="81"/>
        <source>moves the axes {0:.2f} {1} across and turns the axes up to {2:.3f} {3}</source>
        <translation>moves the axes {0:.2f} {1} across and turns the axes up to {2:.3f} {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="112"/>
        <source>{0} track</source>
        <translation>{0} track</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="130"/>
        <source>P1</source>
        <translation>P1</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="143"/>
        <source>the slave</source>
        <translation>the slave</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="144"/>
        <source>moves {0}&apos;s base {1:.2f} {2} (at the touch centroid) and turns it {3:.3f} {4}</source>
        <translation>moves {0}&apos;s base {1:.2f} {2} (at the touch centroid) and turns it {3:.3f} {4}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="178"/>
        <source>Track</source>
        <translation>Track</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/touch_tables.py" line="200"/>
        <source>moves the base at the track&apos;s far end {0:.2f} {1} and turns the travel {2:.4f} {3}</source>
        <translation>moves the base at the track&apos;s far end {0:.2f} {1} and turns the travel {2:.4f} {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="96"/>
        <source>Alignment sensor</source>
        <extracomment>Sensor state (other than ready) -&gt; key of :data:`INDICATOR_LOOKS`.</extracomment>
        <translation>Alignment sensor</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/port_chooser.py" line="34"/>
        <source>Serial port, or a URL such as socket://host:port</source>
        <translation>Serial port, or a URL such as socket://host:port</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/port_chooser.py" line="54"/>
        <source>Simulated</source>
        <translation>Simulated</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/port_chooser.py" line="56"/>
        <source>Simulated LaserBuzz board (training mode)</source>
        <translation>Simulated LaserBuzz board (training mode)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/port_chooser.py" line="38"/>
        <source>Refresh the list of ports</source>
        <translation>Refresh the list of ports</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_dock.py" line="72"/>
        <source>Connect</source>
        <translation>Connect</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_dock.py" line="74"/>
        <source>Disconnect</source>
        <translation>Disconnect</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_dock.py" line="152"/>
        <source>Not connected</source>
        <translation>Not connected</translation>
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
        <translation>Received light (LEVEL)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment_parts.py" line="94"/>
        <source>light: -</source>
        <translation>light: -</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment_parts.py" line="97"/>
        <source>light: %p%</source>
        <translation>light: %p%</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment_parts.py" line="104"/>
        <source>Training: jog the pin</source>
        <translation>Training: jog the pin</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment_parts.py" line="120"/>
        <source>pin {0}, {1}, {2} mm - {3} mm off axis</source>
        <translation>pin {0}, {1}, {2} mm - {3} mm off axis</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="119"/>
        <source>The touch row a laser confirmation (ALIGNED) is recorded into</source>
        <translation>The touch row a laser confirmation (ALIGNED) is recorded into</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="127"/>
        <source>Mute buzzer</source>
        <translation>Mute buzzer</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="128"/>
        <source>Silence the board&apos;s buzzer (BUZ 0) and the app&apos;s sound</source>
        <translation>Silence the board&apos;s buzzer (BUZ 0) and the app&apos;s sound</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="191"/>
        <source>ALIGNED goes to: {0}</source>
        <translation>ALIGNED goes to: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="192"/>
        <source>ALIGNED goes to: no touch row selected</source>
        <translation>ALIGNED goes to: no touch row selected</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="210"/>
        <source>(no port): {0}</source>
        <translation>(no port): {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="252"/>
        <source>The board answered an error: {0}</source>
        <translation>The board answered an error: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="282"/>
        <source>{0}: beam received - the pin is on the hole axis</source>
        <translation>{0}: beam received - the pin is on the hole axis</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="283"/>
        <source>{0}: beam interrupted - the pin is off the hole axis</source>
        <translation>{0}: beam interrupted - the pin is off the hole axis</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="284"/>
        <source>No sensor connected; the rest of BaseCal works without one</source>
        <translation>No sensor connected; the rest of BaseCal works without one</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="285"/>
        <source>{0}: waiting for the board&apos;s HELLO</source>
        <translation>{0}: waiting for the board&apos;s HELLO</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/alignment.py" line="286"/>
        <source>{0}: no data from the board recently (checking)</source>
        <translation>{0}: no data from the board recently (checking)</translation>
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
        <translation>Yaskawa Rx,Ry,Rz (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="38"/>
        <source>ABB quaternion q1..q4</source>
        <translation>ABB quaternion q1..q4</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="39"/>
        <source>UR rotation vector (rad)</source>
        <translation>UR rotation vector (rad)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="40"/>
        <source>3x3 matrix</source>
        <translation>3x3 matrix</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="58"/>
        <source>Rotation convention for poses and copy buttons</source>
        <translation>Rotation convention for poses and copy buttons</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="135"/>
        <source>✖ error: {0}{1}</source>
        <translation>✖ error: {0}{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="221"/>
        <source>Copied to the clipboard ({0})</source>
        <translation>Copied to the clipboard ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/common.py" line="223"/>
        <source>Nothing to copy: not solved yet</source>
        <translation>Nothing to copy: not solved yet</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="48"/>
        <source>Touch</source>
        <translation>Touch</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="48"/>
        <source>Normalised</source>
        <translation>Normalised</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="48"/>
        <source>Flag</source>
        <translation>Flag</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="49"/>
        <source>LOO shift</source>
        <translation>LOO shift</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="49"/>
        <source>LOO rotation</source>
        <translation>LOO rotation</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="49"/>
        <source>Fit without it</source>
        <translation>Fit without it</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="50"/>
        <source>Axis</source>
        <translation>Axis</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="50"/>
        <source>Touches</source>
        <translation>Touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="50"/>
        <source>Off fitted axis</source>
        <translation>Off fitted axis</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="51"/>
        <source>Check</source>
        <translation>Check</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="51"/>
        <source>Measured</source>
        <translation>Measured</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="51"/>
        <source>Predicted</source>
        <translation>Predicted</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="51"/>
        <source>Distance</source>
        <translation>Distance</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="52"/>
        <source>Expected (RMS)</source>
        <translation>Expected (RMS)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="52"/>
        <source>Sigmas</source>
        <translation>Sigmas</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="126"/>
        <source>No diagnostics yet: solve the session first.</source>
        <translation>No diagnostics yet: solve the session first.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="129"/>
        <source>Geometry warnings</source>
        <translation>Geometry warnings</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="137"/>
        <source>Consistency with the touch sigma</source>
        <translation>Consistency with the touch sigma</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="145"/>
        <source>Touches: residuals, outliers, leave-one-out</source>
        <translation>Touches: residuals, outliers, leave-one-out</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="161"/>
        <source>The paper&apos;s 3-touch solutions (Tables I-III)</source>
        <translation>The paper&apos;s 3-touch solutions (Tables I-III)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="170"/>
        <source>Validation checks (not used in the fit)</source>
        <translation>Validation checks (not used in the fit)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="243"/>
        <source>None: the touch geometry is sound.</source>
        <translation>None: the touch geometry is sound.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="255"/>
        <source>{0}: chi-square {1:.2f} for {2} dof, p = {3:.3g}: {4}</source>
        <translation>{0}: chi-square {1:.2f} for {2} dof, p = {3:.3g}: {4}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="257"/>
        <source>; touches scatter like {0:.3f} {1} (touch_sigma {2:.3f} {1})</source>
        <translation>; touches scatter like {0:.3f} {1} (touch_sigma {2:.3f} {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="271"/>
        <source>normalised {0} sigma (chi-square {1}, {2} dof, p {3})</source>
        <translation>normalised {0} sigma (chi-square {1}, {2} dof, p {3})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="272"/>
        <source>; {0} sigma once the outliers are left out</source>
        <translation>; {0} sigma once the outliers are left out</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="274"/>
        <source> (approximate: equal leverage)</source>
        <translation> (approximate: equal leverage)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="278"/>
        <source>cannot solve: {0}</source>
        <translation>cannot solve: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="280"/>
        <source>chi-square {0:.1f}, p {1:.2g}</source>
        <translation>chi-square {0:.1f}, p {1:.2g}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="289"/>
        <source>Not measured: {0}</source>
        <translation>Not measured: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="295"/>
        <source>Outliers: {0} — disable them or touch them again.</source>
        <translation>Outliers: {0} — disable them or touch them again.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="296"/>
        <location filename="../../calib_gui/panels/diagnostics.py" line="299"/>
        <source>{0} ({1} sigma)</source>
        <translation>{0} ({1} sigma)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="298"/>
        <source>Suspect: {0} (the fit is still consistent; about 1 touch in 370 is this far by chance).</source>
        <translation>Suspect: {0} (the fit is still consistent; about 1 touch in 370 is this far by chance).</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="302"/>
        <source>No outliers.</source>
        <translation>No outliers.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="308"/>
        <source>{0}: leaving out {1} moves the result most ({2} {3}, {4} {5}).</source>
        <translation>{0}: leaving out {1} moves the result most ({2} {3}, {4} {5}).</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="326"/>
        <source>spread of {0}&apos;s solutions: {1} {2}</source>
        <translation>spread of {0}&apos;s solutions: {1} {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="335"/>
        <source>{0} first link length per solution pair: {1}; average {2} {3}</source>
        <translation>{0} first link length per solution pair: {1}; average {2} {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="338"/>
        <source> (nominal {0:g})</source>
        <translation> (nominal {0:g})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="352"/>
        <source>predicted from {0}</source>
        <translation>predicted from {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="352"/>
        <source>predicted from the fitted model</source>
        <translation>predicted from the fitted model</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="73"/>
        <source>Record: read from the controller ({0})</source>
        <extracomment>Complete, enabled touches at different joint values an axis needs before it can be fitted. Shortcuts of the panel&apos;s buttons (the positioner tab installs them). The last line&apos;s colours: what is missing (amber), and touches that do not agree (the verdict&apos;s red).</extracomment>
        <translation>Record: read from the controller ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="74"/>
        <source>; type the {0}</source>
        <translation>; type the {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="76"/>
        <source>Record: laser-confirmed — align on the laser, then type or read X Y Z</source>
        <translation>Record: laser-confirmed — align on the laser, then type or read X Y Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="77"/>
        <source>Record: type X Y Z from the pendant (visual alignment)</source>
        <translation>Record: type X Y Z from the pendant (visual alignment)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="84"/>
        <source>  ✔ recorded</source>
        <translation>  ✔ recorded</translation>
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
        <translation>row {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="55"/>
        <source>Enable {0}</source>
        <translation>Enable {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="55"/>
        <source>Disable {0}</source>
        <translation>Disable {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="63"/>
        <location filename="../../calib_gui/views/point_table.py" line="81"/>
        <source>{0}, row {1}: {2}</source>
        <extracomment>Rows (the first and last halves) whose values set the number columns&apos; widths. Qt&apos;s header measures this many sections at each end for its size hint (each asking the model ~9 roles). Style of an editor holding a value the cell refuses.</extracomment>
        <translation>{0}, row {1}: {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="69"/>
        <source>Edit {0} of {1}</source>
        <translation>Edit {0} of {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="90"/>
        <source>Took X Y Z from the pose; {0}</source>
        <translation>Took X Y Z from the pose; {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="90"/>
        <source>Took X Y Z from the pose</source>
        <translation>Took X Y Z from the pose</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="125"/>
        <source>Add {0} rows</source>
        <translation>Add {0} rows</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="131"/>
        <location filename="../../calib_gui/models/editing.py" line="137"/>
        <source>Remove row</source>
        <translation>Remove row</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="131"/>
        <location filename="../../calib_gui/models/editing.py" line="137"/>
        <source>Remove {0} rows</source>
        <translation>Remove {0} rows</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="160"/>
        <source>Clear {0} cells</source>
        <translation>Clear {0} cells</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="160"/>
        <source>Clear 1 cell</source>
        <translation>Clear 1 cell</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="86"/>
        <source>Touch {0} of {1}: axis {2}, {3}</source>
        <translation>Touch {0} of {1}: axis {2}, {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="89"/>
        <source>Drive {0} to {1} {2}</source>
        <translation>Drive {0} to {1} {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="91"/>
        <source> (keep {0})</source>
        <translation> (keep {0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="93"/>
        <source>Touch feature {0}</source>
        <translation>Touch feature {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="95"/>
        <source>Touch the same feature as the other {0} touches</source>
        <translation>Touch the same feature as the other {0} touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="107"/>
        <source>{0} needs {1} more touches</source>
        <translation>{0} needs {1} more touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="107"/>
        <source>{0} needs {1} more touch</source>
        <translation>{0} needs {1} more touch</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="115"/>
        <source>For a result: {0}</source>
        <translation>For a result: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="116"/>
        <source>Enough touches for a result; every further touch makes it more certain</source>
        <translation>Enough touches for a result; every further touch makes it more certain</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="121"/>
        <source>A typo in one {0} touch would be found but not named: one more {0} touch at {1} names it</source>
        <translation>A typo in one {0} touch would be found but not named: one more {0} touch at {1} names it</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="131"/>
        <source>{0} does not fit the other touches: check what was typed, or touch it again</source>
        <translation>{0} does not fit the other touches: check what was typed, or touch it again</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="133"/>
        <source>One of {0} does not fit the other touches: check what was typed, or touch them again</source>
        <translation>One of {0} does not fit the other touches: check what was typed, or touch them again</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="134"/>
        <source> or </source>
        <translation> or </translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="135"/>
        <source>The touches do not agree with each other (see Diagnostics): more than one may be off</source>
        <translation>The touches do not agree with each other (see Diagnostics): more than one may be off</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="178"/>
        <source>◀ Back ({0})</source>
        <translation>◀ Back ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="179"/>
        <source>Skip ▶ ({0})</source>
        <translation>Skip ▶ ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="180"/>
        <source>End guided mode</source>
        <translation>End guided mode</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="186"/>
        <source>Go to the previous touch of the plan</source>
        <translation>Go to the previous touch of the plan</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="187"/>
        <source>Leave this touch for later and go to the next one</source>
        <translation>Leave this touch for later and go to the next one</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="215"/>
        <source>Guided mode: no touches planned yet</source>
        <translation>Guided mode: no touches planned yet</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="216"/>
        <source>Plan touches… → Use this plan creates the rows</source>
        <translation>Plan touches… → Use this plan creates the rows</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="223"/>
        <source>  ⚠ does not fit the others</source>
        <translation>  ⚠ does not fit the others</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="227"/>
        <source>All {0} touches recorded. </source>
        <translation>All {0} touches recorded. </translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="228"/>
        <source>{0} of {1} recorded. </source>
        <translation>{0} of {1} recorded. </translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="231"/>
        <source>One more {0} touch at {1} would tell which</source>
        <translation>One more {0} touch at {1} would tell which</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="233"/>
        <source>{0}. {1}</source>
        <translation>{0}. {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/guide.py" line="238"/>
        <location filename="../../calib_gui/panels/verdict.py" line="68"/>
        <source>Add a {0} touch at {1}</source>
        <translation>Add a {0} touch at {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="29"/>
        <source>least squares</source>
        <extracomment>How a pair&apos;s method is shown (session key -&gt; text marked for translation, shown with tr()).</extracomment>
        <translation>least squares</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="29"/>
        <source>paper</source>
        <translation>paper</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="58"/>
        <source>Rotation sigma</source>
        <translation>Rotation sigma</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="58"/>
        <source>Translation sigma</source>
        <translation>Translation sigma</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="69"/>
        <source>Track travel</source>
        <translation>Track travel</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="73"/>
        <source>Copy pose</source>
        <translation>Copy pose</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="73"/>
        <source>X, Y, Z and rotation in the chosen convention</source>
        <translation>X, Y, Z and rotation in the chosen convention</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="74"/>
        <source>The transform as 4 tab-separated lines</source>
        <translation>The transform as 4 tab-separated lines</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="93"/>
        <source>No robot pair: add one with &apos;Add pair&apos;</source>
        <translation>No robot pair: add one with &apos;Add pair&apos;</translation>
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
        <translation>{0}&apos;s base at track zero in {1}&apos;s base (p_{1} = T p_{0}), {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="108"/>
        <source>{0}&apos;s base in {1}&apos;s base (p_{1} = T p_{0}), {2}</source>
        <translation>{0}&apos;s base in {1}&apos;s base (p_{1} = T p_{0}), {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="113"/>
        <source>direction ({0}) in {1}&apos;s base, {2} {3} {4}; scale {5} {2} {6} {7}/{7}</source>
        <translation>direction ({0}) in {1}&apos;s base, {2} {3} {4}; scale {5} {2} {6} {7}/{7}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="119"/>
        <source>— (not solved)</source>
        <translation>— (not solved)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="134"/>
        <source>{0} (at the touch centroid)</source>
        <translation>{0} (at the touch centroid)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="53"/>
        <location filename="../../calib_gui/panels/results.py" line="137"/>
        <source>Axis angle</source>
        <translation>Axis angle</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="54"/>
        <location filename="../../calib_gui/panels/results.py" line="138"/>
        <source>Common normal</source>
        <translation>Common normal</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/nominal.py" line="23"/>
        <location filename="../../calib_gui/panels/results.py" line="208"/>
        <source>Nominal</source>
        <extracomment>The actual values are in &quot;Link geometry&quot; just above (and in each deviation&apos;s tooltip).</extracomment>
        <translation>Nominal</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/nominal.py" line="23"/>
        <location filename="../../calib_gui/panels/results.py" line="196"/>
        <source>Tolerance</source>
        <translation>Tolerance</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/nominal.py" line="23"/>
        <source>Deviation</source>
        <translation>Deviation</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/nominal.py" line="23"/>
        <source>Result</source>
        <translation>Result</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="50"/>
        <location filename="../../calib_gui/panels/results.py" line="119"/>
        <source>Origin</source>
        <translation>Origin</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="119"/>
        <source>Origin sigma</source>
        <translation>Origin sigma</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="119"/>
        <source>Direction</source>
        <translation>Direction</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/diagnostics.py" line="50"/>
        <location filename="../../calib_gui/panels/results.py" line="120"/>
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="59"/>
        <location filename="../../calib_gui/panels/results.py" line="120"/>
        <source>Residual RMS / max</source>
        <translation>Residual RMS / max</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="120"/>
        <source>Touches used</source>
        <translation>Touches used</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="134"/>
        <source>Link geometry</source>
        <extracomment>per axis: {row key: value label}</extracomment>
        <translation>Link geometry</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/pair_results.py" line="59"/>
        <location filename="../../calib_gui/panels/results.py" line="138"/>
        <source>chi² / dof</source>
        <translation>chi² / dof</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="144"/>
        <source>Deviation from nominal</source>
        <translation>Deviation from nominal</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="146"/>
        <source>Nominals and tolerances are saved in the session; the export gives the same verdict. No tolerance: |deviation| ≤ 3σ.</source>
        <translation>Nominals and tolerances are saved in the session; the export gives the same verdict. No tolerance: |deviation| ≤ 3σ.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="158"/>
        <location filename="../../calib_gui/core_notes.py" line="459"/>
        <location filename="../../calib_gui/core_notes.py" line="536"/>
        <location filename="../../calib_gui/panels/results.py" line="160"/>
        <source>none</source>
        <extracomment>PASS / FAIL / &quot;&quot; per quantity, as shown (for tests and reports).</extracomment>
        <translation>none</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="161"/>
        <source>Nominal {0} from the drawing; empty for none</source>
        <translation>Nominal {0} from the drawing; empty for none</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="165"/>
        <source>3 sigma</source>
        <translation>3 sigma</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="166"/>
        <source>Allowed |deviation| of the {0} (saved in the session);
empty: the rule is |deviation| &lt;= 3 sigma</source>
        <translation>Allowed |deviation| of the {0} (saved in the session);
empty: the rule is |deviation| &lt;= 3 sigma</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="172"/>
        <source>Copy axes</source>
        <translation>Copy axes</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="172"/>
        <source>Axis origins, directions and frames (in the chosen convention)</source>
        <translation>Axis origins, directions and frames (in the chosen convention)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="173"/>
        <source>Copy link geometry</source>
        <translation>Copy link geometry</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="173"/>
        <source>Link length, axis angle and common normal with sigma</source>
        <translation>Link length, axis angle and common normal with sigma</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="200"/>
        <source>Tolerance {0}: must be a positive number (empty for the 3-sigma rule), got {1}</source>
        <translation>Tolerance {0}: must be a positive number (empty for the 3-sigma rule), got {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="232"/>
        <source> ({0} left out of the fit)</source>
        <translation> ({0} left out of the fit)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="240"/>
        <source>No positioner: add one with &apos;Add positioner&apos;</source>
        <translation>No positioner: add one with &apos;Add positioner&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="249"/>
        <source>{0}: axes in {1}&apos;s base ({2} fit)</source>
        <translation>{0}: axes in {1}&apos;s base ({2} fit)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="252"/>
        <source>Axis {0}: {1}</source>
        <translation>Axis {0}: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="261"/>
        <source>{0} {1} across / {2} along {3}</source>
        <translation>{0} {1} across / {2} along {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="230"/>
        <source>{0} of {1}</source>
        <translation>{0} of {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="275"/>
        <source>— (needs two solved axes)</source>
        <translation>— (needs two solved axes)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="286"/>
        <source>Centre of the first feature&apos;s circle, on the axis line</source>
        <translation>Centre of the first feature&apos;s circle, on the axis line</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="287"/>
        <source>1-sigma of the origin across the axis (what matters) / along it</source>
        <translation>1-sigma of the origin across the axis (what matters) / along it</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="288"/>
        <source>Axis frame in the chosen convention: Z along the axis, X toward the feature at zero</source>
        <translation>Axis frame in the chosen convention: Z along the axis, X toward the feature at zero</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="333"/>
        <source>actual {0}, nominal {1:g} {2}: |deviation| {3:.3f} {2}; rule: {4}</source>
        <translation>actual {0}, nominal {1:g} {2}: |deviation| {3:.3f} {2}; rule: {4}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="337"/>
        <source>— no rule</source>
        <translation>— no rule</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="337"/>
        <source>No sigma for this quantity: give a tolerance</source>
        <translation>No sigma for this quantity: give a tolerance</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="341"/>
        <source>✔ PASS (≤ {0})</source>
        <translation>✔ PASS (≤ {0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="341"/>
        <source>✖ FAIL (&gt; {0})</source>
        <translation>✖ FAIL (&gt; {0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="58"/>
        <source>&apos;plate&apos;: the point in the positioner&apos;s TCP frame; a robot: as read in its base at home</source>
        <translation>&apos;plate&apos;: the point in the positioner&apos;s TCP frame; a robot: as read in its base at home</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="68"/>
        <source>Positioner:</source>
        <translation>Positioner:</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="69"/>
        <source>Joints:</source>
        <translation>Joints:</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="70"/>
        <source>Point (X Y Z):</source>
        <translation>Point (X Y Z):</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="71"/>
        <source>Point given in:</source>
        <translation>Point given in:</translation>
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
        <translation>Track values:</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="85"/>
        <source>1-sigma</source>
        <translation>1-sigma</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="86"/>
        <source>Origin of each robot&apos;s base in the world at its track value; its 1-sigma includes the track&apos;s travel, growing away from track zero</source>
        <translation>Origin of each robot&apos;s base in the world at its track value; its 1-sigma includes the track&apos;s travel, growing away from track zero</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="92"/>
        <source>Bases on tracks (origin in the world):</source>
        <translation>Bases on tracks (origin in the world):</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="121"/>
        <source>plate</source>
        <translation>plate</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="149"/>
        <source>track value of robot {0} (calibrated from {1:g} to {2:g} {3})</source>
        <translation>track value of robot {0} (calibrated from {1:g} to {2:g} {3})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="151"/>
        <source>track value of robot {0}</source>
        <translation>track value of robot {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="228"/>
        <source>joint {0} ({1})</source>
        <translation>joint {0} ({1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="254"/>
        <source>No positioner in this session.</source>
        <translation>No positioner in this session.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="270"/>
        <location filename="../../calib_gui/views/drawing.py" line="26"/>
        <source>{0} (world)</source>
        <translation>{0} (world)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="273"/>
        <source>Kinematics of {0} as measured by {1}; {2} in each robot&apos;s base</source>
        <translation>Kinematics of {0} as measured by {1}; {2} in each robot&apos;s base</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="275"/>
        <source>{0} at track {1} {2}</source>
        <translation>{0} at track {1} {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/where.py" line="278"/>
        <source> With {0}&apos;s measurement: {1} {2} away.</source>
        <translation> With {0}&apos;s measurement: {1} {2} away.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="38"/>
        <source>&amp;Guided mode</source>
        <translation>&amp;Guided mode</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="41"/>
        <source>Show the next touch to make, in large type ({0}: skip, {1}: back)</source>
        <translation>Show the next touch to make, in large type ({0}: skip, {1}: back)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="82"/>
        <source>Plan not used: {0}</source>
        <extracomment>The touch the guided mode is on: (axis, row).</extracomment>
        <translation>Plan not used: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="85"/>
        <source>Use plan &apos;{0}&apos;</source>
        <translation>Use plan &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="91"/>
        <source>remove empty rows</source>
        <translation>remove empty rows</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="95"/>
        <source>add the plan&apos;s rows</source>
        <translation>add the plan&apos;s rows</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="100"/>
        <source>Plan &apos;{0}&apos;: {1} touches to make; the panel above the tables says which</source>
        <translation>Plan &apos;{0}&apos;: {1} touches to make; the panel above the tables says which</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="204"/>
        <source>add a {0} touch</source>
        <translation>add a {0} touch</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="206"/>
        <source>{0}: one more touch at {1}; the panel above the tables says where</source>
        <translation>{0}: one more touch at {1}; the panel above the tables says where</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/guided.py" line="207"/>
        <source>{0}: one more touch at {1}: touch it and type X Y Z</source>
        <translation>{0}: one more touch at {1}: touch it and type X Y Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="73"/>
        <source>Add &amp;robot</source>
        <extracomment>The narrowest the results column beside a pair table may be (its pose table, X..C, is ~360 px). Called before focusing a widget of this tab (the window makes the tab current).</extracomment>
        <translation>Add &amp;robot</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="76"/>
        <source>Remove robot</source>
        <translation>Remove robot</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="78"/>
        <source>Add p&amp;air</source>
        <translation>Add p&amp;air</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="81"/>
        <source>Remove pair</source>
        <translation>Remove pair</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="84"/>
        <source>Robots</source>
        <translation>Robots</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="90"/>
        <source>Type or F2 to rename a robot; its pairs and positioners follow</source>
        <translation>Type or F2 to rename a robot; its pairs and positioners follow</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="108"/>
        <source>least squares: rigid fit on all touches (default);
paper: circle P1..P3 + direction P4</source>
        <translation>least squares: rigid fit on all touches (default);
paper: circle P1..P3 + direction P4</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="109"/>
        <source>on a trac&amp;k</source>
        <translation>on a trac&amp;k</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="111"/>
        <source>The slave rides a track (a linear 7th axis): each touch records the track value
its pendant shows, and the fit finds the track&apos;s direction with the base</source>
        <translation>The slave rides a track (a linear 7th axis): each touch records the track value
its pendant shows, and the fit finds the track&apos;s direction with the base</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="118"/>
        <source>Mas&amp;ter</source>
        <translation>Mas&amp;ter</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="119"/>
        <source>S&amp;lave</source>
        <translation>S&amp;lave</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="123"/>
        <source>Met&amp;hod</source>
        <translation>Met&amp;hod</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="129"/>
        <source>No robot pair yet. Add a second robot, then &apos;Add pair&apos; (Ctrl+Shift+A).</source>
        <translation>No robot pair yet. Add a second robot, then &apos;Add pair&apos; (Ctrl+Shift+A).</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="154"/>
        <location filename="../../calib_gui/tabs/positioner.py" line="146"/>
        <source>Results</source>
        <translation>Results</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="270"/>
        <source>add a point</source>
        <translation>add a point</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="275"/>
        <source>{0}: touch it near ({1}) in {2}&apos;s base and type both pendants&apos; readings</source>
        <translation>{0}: touch it near ({1}) in {2}&apos;s base and type both pendants&apos; readings</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/track_box.py" line="45"/>
        <source>The robot on the track touches one fixed point with the track at several values;
the fit finds the track&apos;s direction from them (with the pair touches that record a track value)</source>
        <extracomment>One table per session track (``tracks[k]``), in :attr:`tabs`.</extracomment>
        <translation>The robot on the track touches one fixed point with the track at several values;
the fit finds the track&apos;s direction from them (with the pair touches that record a track value)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/track_box.py" line="50"/>
        <source>Add track touch</source>
        <translation>Add track touch</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/track_box.py" line="52"/>
        <source>Remove track touch</source>
        <translation>Remove track touch</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/track_box.py" line="126"/>
        <source>Track of {0}: touches of one fixed point at several track values</source>
        <translation>Track of {0}: touches of one fixed point at several track values</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/track_box.py" line="111"/>
        <source>Track of {0}</source>
        <translation>Track of {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/common.py" line="93"/>
        <location filename="../../calib_gui/tabs/multi_robot.py" line="156"/>
        <location filename="../../calib_gui/tabs/positioner.py" line="148"/>
        <source>Diagnostics</source>
        <translation>Diagnostics</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/common.py" line="161"/>
        <source>Nothing to diagnose here yet.</source>
        <translation>Nothing to diagnose here yet.</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/common.py" line="163"/>
        <source>Diagnosing…</source>
        <translation>Diagnosing…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/common.py" line="163"/>
        <source>No diagnostics: this part is not solved (see Results).</source>
        <translation>No diagnostics: this part is not solved (see Results).</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="75"/>
        <source>Add &amp;positioner</source>
        <extracomment>The results column keeps at least this width when the touch tables take what they need. Called before focusing a widget of this tab (the window makes the tab current).</extracomment>
        <translation>Add &amp;positioner</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="78"/>
        <source>Remove positioner</source>
        <translation>Remove positioner</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="80"/>
        <source>Add a&amp;xis</source>
        <translation>Add a&amp;xis</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="83"/>
        <source>Plan &amp;touches…</source>
        <translation>Plan &amp;touches…</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="84"/>
        <source>Predict and compare the uncertainty of touch plans for this positioner</source>
        <translation>Predict and compare the uncertainty of touch plans for this positioner</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="58"/>
        <source>known angles</source>
        <extracomment>How a positioner fit is shown (session key -&gt; text marked for translation, shown with tr()).</extracomment>
        <translation>known angles</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/results.py" line="58"/>
        <source>circle</source>
        <translation>circle</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="105"/>
        <source>known angles: maximum-likelihood fit using the joint values (default);
circle: plane + circle per axis, as in the paper</source>
        <extracomment>The plan dialog last opened (non-modal), if still open.</extracomment>
        <translation>known angles: maximum-likelihood fit using the joint values (default);
circle: plane + circle per axis, as in the paper</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="108"/>
        <source>The positioner whose axes are shown below (a cell can have several; Ctrl+Shift+P adds one)</source>
        <translation>The positioner whose axes are shown below (a cell can have several; Ctrl+Shift+P adds one)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="109"/>
        <source>The positioner&apos;s name: used in results, exports and controller files</source>
        <translation>The positioner&apos;s name: used in results, exports and controller files</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="110"/>
        <source>The robot whose TCP touched this positioner&apos;s features: its base frame is the
frame the touches&apos; X Y Z are in</source>
        <translation>The robot whose TCP touched this positioner&apos;s features: its base frame is the
frame the touches&apos; X Y Z are in</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="114"/>
        <source>Posi&amp;tioner</source>
        <translation>Posi&amp;tioner</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="115"/>
        <source>&amp;Name</source>
        <translation>&amp;Name</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="119"/>
        <source>&amp;Measured by</source>
        <translation>&amp;Measured by</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="120"/>
        <source>F&amp;it</source>
        <translation>F&amp;it</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="128"/>
        <source>No positioner yet. Add one with &apos;Add positioner&apos; (Ctrl+Shift+P).</source>
        <translation>No positioner yet. Add one with &apos;Add positioner&apos; (Ctrl+Shift+P).</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="317"/>
        <source>Axis {0}  (Alt+{0}: its table)</source>
        <translation>Axis {0}  (Alt+{0}: its table)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="322"/>
        <source>Name of axis {0} (its joint column in both tables); axes go in kinematic order, ground first,
e.g. tilt, then turn</source>
        <translation>Name of axis {0} (its joint column in both tables); axes go in kinematic order, ground first,
e.g. tilt, then turn</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="326"/>
        <source>Remove axis</source>
        <translation>Remove axis</translation>
    </message>
    <message>
        <location filename="../../calib_gui/tabs/positioner.py" line="329"/>
        <source>Axis {0} name</source>
        <translation>Axis {0} name</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/editing.py" line="125"/>
        <location filename="../../calib_gui/views/point_table.py" line="187"/>
        <source>Add row</source>
        <extracomment>The column a new row starts in once a key is typed (Enter on the last row), else None.</extracomment>
        <translation>Add row</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/point_table.py" line="188"/>
        <source>Remove rows</source>
        <translation>Remove rows</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/point_table.py" line="189"/>
        <source>Paste</source>
        <translation>Paste</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/point_table.py" line="190"/>
        <source>Copy</source>
        <translation>Copy</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/point_table.py" line="302"/>
        <source>The last row is still empty: type its values first</source>
        <translation>The last row is still empty: type its values first</translation>
    </message>
    <message>
        <location filename="../../calib_gui/views/point_table.py" line="306"/>
        <source>End of the table: type to start a new row</source>
        <translation>End of the table: type to start a new row</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="41"/>
        <source>Invalid robot address</source>
        <extracomment>Robot error class -&gt; heading (the most specific class in the error&apos;s MRO wins).</extracomment>
        <translation>Invalid robot address</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="42"/>
        <source>The controller&apos;s client library is not installed</source>
        <translation>The controller&apos;s client library is not installed</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="43"/>
        <source>Cannot reach the controller</source>
        <translation>Cannot reach the controller</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="44"/>
        <source>Connection to the controller lost</source>
        <translation>Connection to the controller lost</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="45"/>
        <source>The controller stopped answering</source>
        <translation>The controller stopped answering</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="46"/>
        <source>No fresh reading from the controller</source>
        <translation>No fresh reading from the controller</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="47"/>
        <source>The controller&apos;s answer cannot be understood</source>
        <translation>The controller&apos;s answer cannot be understood</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="48"/>
        <location filename="../../calib_gui/panels/device_texts.py" line="49"/>
        <source>Robot controller fault</source>
        <translation>Robot controller fault</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="53"/>
        <source>Cannot open the port</source>
        <extracomment>Sensor error class -&gt; heading; a ValueError is the factory refusing the port or URL.</extracomment>
        <translation>Cannot open the port</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="54"/>
        <source>No greeting from the board</source>
        <translation>No greeting from the board</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="55"/>
        <source>Not a supported LaserBuzz board</source>
        <translation>Not a supported LaserBuzz board</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="56"/>
        <source>Sensor lost</source>
        <translation>Sensor lost</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="57"/>
        <source>The sensor stopped answering</source>
        <translation>The sensor stopped answering</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="58"/>
        <location filename="../../calib_gui/panels/device_texts.py" line="60"/>
        <source>Sensor fault</source>
        <translation>Sensor fault</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="59"/>
        <source>Invalid port or URL</source>
        <translation>Invalid port or URL</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="64"/>
        <source>disconnected</source>
        <extracomment>State value (robot and sensor) -&gt; its word in the status line.</extracomment>
        <translation>disconnected</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="65"/>
        <source>connecting</source>
        <translation>connecting</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="66"/>
        <source>connected</source>
        <translation>connected</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="67"/>
        <source>ready</source>
        <translation>ready</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="68"/>
        <source>no fresh data</source>
        <translation>no fresh data</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/device_texts.py" line="69"/>
        <source>fault</source>
        <translation>fault</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="25"/>
        <source>✔ ALIGNED</source>
        <extracomment>Laser sensor looks.</extracomment>
        <translation>✔ ALIGNED</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="26"/>
        <source>✖ NOT ALIGNED</source>
        <translation>✖ NOT ALIGNED</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="27"/>
        <source>– NO DEVICE</source>
        <translation>– NO DEVICE</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="28"/>
        <location filename="../../calib_gui/panels/indicator.py" line="36"/>
        <source>… CONNECTING</source>
        <translation>… CONNECTING</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="29"/>
        <location filename="../../calib_gui/panels/indicator.py" line="37"/>
        <source>⏸ NO DATA</source>
        <translation>⏸ NO DATA</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="30"/>
        <location filename="../../calib_gui/panels/indicator.py" line="38"/>
        <source>⚠ FAULT</source>
        <translation>⚠ FAULT</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="34"/>
        <source>✔ CONNECTED</source>
        <extracomment>Robot controller looks (same colours for the same meaning).</extracomment>
        <translation>✔ CONNECTED</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/indicator.py" line="35"/>
        <source>– NOT CONNECTED</source>
        <translation>– NOT CONNECTED</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/jog_pad.py" line="31"/>
        <source>Jog step</source>
        <translation>Jog step</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/jog_pad.py" line="32"/>
        <source>Step</source>
        <translation>Step</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="86"/>
        <location filename="../../calib_gui/robot_wiring.py" line="66"/>
        <source>Robot</source>
        <extracomment>Seconds a Record waits for a reading taken after the key press. Robot state -&gt; key of :data:`ROBOT_LOOKS`.</extracomment>
        <translation>Robot</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="112"/>
        <source>Record touch (F9)</source>
        <translation>Record touch (F9)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="114"/>
        <source>Read the TCP and the positioner&apos;s joints from the controller into the selected row, then go to the next row (one undo step)</source>
        <translation>Read the TCP and the positioner&apos;s joints from the controller into the selected row, then go to the next row (one undo step)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="118"/>
        <source>Auto-record on ALIGNED</source>
        <translation>Auto-record on ALIGNED</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="120"/>
        <source>Record the touch whenever the laser sensor reports ALIGNED</source>
        <translation>Record the touch whenever the laser sensor reports ALIGNED</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="187"/>
        <source>Record goes to: {0}</source>
        <translation>Record goes to: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="188"/>
        <source>Record goes to: no touch row selected</source>
        <translation>Record goes to: no touch row selected</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="198"/>
        <source>(no address): {0}</source>
        <translation>(no address): {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="237"/>
        <source>not connected: press Connect in the Robot dock first</source>
        <translation>not connected: press Connect in the Robot dock first</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="277"/>
        <source>{0}: reading the controller</source>
        <translation>{0}: reading the controller</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="278"/>
        <source>No robot connected; type the touches, or choose a driver and Connect</source>
        <translation>No robot connected; type the touches, or choose a driver and Connect</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="279"/>
        <source>{0}: connecting</source>
        <translation>{0}: connecting</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot.py" line="280"/>
        <source>{0}: no fresh reading for a while (controller silent?)</source>
        <translation>{0}: no fresh reading for a while (controller silent?)</translation>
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
        <translation>Simulated cell (training)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="46"/>
        <source>&amp;Driver</source>
        <translation>&amp;Driver</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="49"/>
        <source>Host name or IP address (options after &apos;?&apos;, see docs/robot-connections.md), or a full URL such as kuka://10.0.0.5:7000</source>
        <translation>Host name or IP address (options after &apos;?&apos;, see docs/robot-connections.md), or a full URL such as kuka://10.0.0.5:7000</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="51"/>
        <source>&amp;Address</source>
        <translation>&amp;Address</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="54"/>
        <source>The controller&apos;s external axes giving the positioner&apos;s joints, in axis order (e.g. E1, E2); empty: type the joint values</source>
        <translation>The controller&apos;s external axes giving the positioner&apos;s joints, in axis order (e.g. E1, E2); empty: type the joint values</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="56"/>
        <source>&amp;External axes</source>
        <translation>&amp;External axes</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="59"/>
        <source>The controller&apos;s external axis giving the track position of a robot on a track (e.g. E1 on a KUKA KL track, eax_a on an ABB IRBT); empty: type the track values</source>
        <translation>The controller&apos;s external axis giving the track position of a robot on a track (e.g. E1 on a KUKA KL track, eax_a on an ABB IRBT); empty: type the track values</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_form.py" line="61"/>
        <source>Track axis</source>
        <translation>Track axis</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="30"/>
        <source>Training: simulated cell</source>
        <extracomment>The simulated positioner&apos;s joints (names as in the cell&apos;s session) and their controller axes.</extracomment>
        <translation>Training: simulated cell</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="43"/>
        <source> deg</source>
        <translation> deg</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="45"/>
        <source>Positioner joint {0} (external axis {1})</source>
        <translation>Positioner joint {0} (external axis {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="53"/>
        <source>Approach</source>
        <translation>Approach</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="55"/>
        <source>Move the robot near the feature (a fraction of a mm off its hole axis)</source>
        <translation>Move the robot near the feature (a fraction of a mm off its hole axis)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="59"/>
        <source>Feature</source>
        <translation>Feature</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="60"/>
        <source>Jog (robot base frame)</source>
        <translation>Jog (robot base frame)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/robot_training.py" line="115"/>
        <source>{0} mm off the axis of {1}</source>
        <translation>{0} mm off the axis of {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/robot_wiring.py" line="66"/>
        <source>Laser</source>
        <translation>Laser</translation>
    </message>
    <message>
        <location filename="../../calib_gui/robot_wiring.py" line="74"/>
        <source>⚠ {0} FAULT: {1}</source>
        <translation>⚠ {0} FAULT: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/robot_wiring.py" line="76"/>
        <source>⏸ {0}: no data</source>
        <translation>⏸ {0}: no data</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="123"/>
        <source>{0} / new row {1}</source>
        <extracomment>Auto-record waits this long after ALIGNED and records only if the laser still says ALIGNED (a jog that only crosses the beam records nothing). ... and only if the TCP moved this far (mm) since the last auto-recorded touch (one record per touch).</extracomment>
        <translation>{0} / new row {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="125"/>
        <source> (slave)</source>
        <translation> (slave)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="125"/>
        <source> (master)</source>
        <translation> (master)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="140"/>
        <source>Record touch: no robot connected (Robot dock: choose a driver, Connect)</source>
        <translation>Record touch: no robot connected (Robot dock: choose a driver, Connect)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="143"/>
        <source>Record touch: select the touch row to record into first</source>
        <translation>Record touch: select the touch row to record into first</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="160"/>
        <source>Record touch: {0}</source>
        <translation>Record touch: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="173"/>
        <source>Record {0} from the controller</source>
        <translation>Record {0} from the controller</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="175"/>
        <source>, joints {0}</source>
        <translation>, joints {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="176"/>
        <source> (no external axes mapped: type the joint values)</source>
        <translation> (no external axes mapped: type the joint values)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="178"/>
        <source>, track {0}</source>
        <translation>, track {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="178"/>
        <source> (no track axis named: type the track value)</source>
        <translation> (no track axis named: type the track value)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="181"/>
        <source>Recorded {0} from {1}</source>
        <translation>Recorded {0} from {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/recording.py" line="182"/>
        <source> - laser aligned</source>
        <translation> - laser aligned</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="277"/>
        <source>World frame: {0}</source>
        <extracomment>Whether the last world change re-expressed the results (True) or needed a solve.</extracomment>
        <translation>World frame: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="277"/>
        <source>first robot</source>
        <translation>first robot</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="278"/>
        <source>World frame: {0}&apos;s base</source>
        <translation>World frame: {0}&apos;s base</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="279"/>
        <source> (frames re-expressed, no refit)</source>
        <translation> (frames re-expressed, no refit)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="294"/>
        <source>Cannot apply the suggestion: {0} is not a touch</source>
        <translation>Cannot apply the suggestion: {0} is not a touch</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="304"/>
        <source>Cannot apply the suggestion: {0} is gone</source>
        <translation>Cannot apply the suggestion: {0} is gone</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="311"/>
        <source>{0} changed since the suggestion: not applied</source>
        <translation>{0} changed since the suggestion: not applied</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="315"/>
        <source>Did you mean: {0} ({1})</source>
        <translation>Did you mean: {0} ({1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="316"/>
        <source>Applied: {0} (Undo takes it back)</source>
        <translation>Applied: {0} (Undo takes it back)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/controller.py" line="335"/>
        <location filename="../../calib_gui/session/scheduler.py" line="177"/>
        <source>could not solve: {0}</source>
        <translation>could not solve: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="54"/>
        <source>Apply: {0}{1} {2} → {3}</source>
        <translation>Apply: {0}{1} {2} → {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="121"/>
        <source>One click changes this value (Undo takes it back)</source>
        <translation>One click changes this value (Undo takes it back)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="113"/>
        <source>A new row for that touch, its readings empty: touch it and type what the pendant reads</source>
        <translation>A new row for that touch, its readings empty: touch it and type what the pendant reads</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="53"/>
        <source>If {0}: {1}{2} → {3}</source>
        <translation>If {0}: {1}{2} → {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="123"/>
        <source>Only one of {0} is typed wrong: click this only if you know it is {1}</source>
        <translation>Only one of {0} is typed wrong: click this only if you know it is {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="150"/>
        <source>: suspect {0}</source>
        <translation>: suspect {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="151"/>
        <location filename="../../calib_gui/session/scheduler.py" line="190"/>
        <source> (+{0} more)</source>
        <translation> (+{0} more)</translation>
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
        <translation>outlier</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="36"/>
        <source>one of</source>
        <translation>one of</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="37"/>
        <source>suspect</source>
        <translation>suspect</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="38"/>
        <source>unchecked</source>
        <translation>unchecked</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="111"/>
        <location filename="../../calib_gui/core_text.py" line="39"/>
        <source>consistent</source>
        <translation>consistent</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="40"/>
        <source>inconsistent</source>
        <translation>inconsistent</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="41"/>
        <source>failed</source>
        <translation>failed</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="42"/>
        <source>laser</source>
        <translation>laser</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="43"/>
        <source>visual</source>
        <translation>visual</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="124"/>
        <location filename="../../calib_gui/core_text.py" line="44"/>
        <source>master</source>
        <translation>master</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="127"/>
        <location filename="../../calib_gui/core_text.py" line="45"/>
        <source>slave</source>
        <translation>slave</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="47"/>
        <source>X Y Z</source>
        <translation>X Y Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="48"/>
        <source>joints</source>
        <translation>joints</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="49"/>
        <source>track value</source>
        <translation>track value</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="51"/>
        <source>sign</source>
        <translation>sign</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="52"/>
        <source>swap</source>
        <translation>swap</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="53"/>
        <source>digit</source>
        <translation>digit</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="54"/>
        <source>decimal</source>
        <translation>decimal</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="55"/>
        <source>columns</source>
        <translation>columns</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="62"/>
        <source>{0}: no such file or folder</source>
        <extracomment>errno -&gt; what the GUI says when a file cannot be read or written, ``{0}`` the file&apos;s name (the system&apos;s own words, ``OSError.strerror``, are in the language the system was installed in).</extracomment>
        <translation>{0}: no such file or folder</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="63"/>
        <source>{0}: permission denied</source>
        <translation>{0}: permission denied</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="64"/>
        <source>{0}: operation not permitted</source>
        <translation>{0}: operation not permitted</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="65"/>
        <source>{0}: no space left on the disk</source>
        <translation>{0}: no space left on the disk</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="66"/>
        <source>{0}: the disk is read-only</source>
        <translation>{0}: the disk is read-only</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="67"/>
        <source>{0}: already exists</source>
        <translation>{0}: already exists</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="68"/>
        <source>{0}: is a folder, not a file</source>
        <translation>{0}: is a folder, not a file</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="69"/>
        <source>{0}: a part of the path is a file, not a folder</source>
        <translation>{0}: a part of the path is a file, not a folder</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="70"/>
        <source>{0}: the name is too long</source>
        <translation>{0}: the name is too long</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="71"/>
        <source>{0}: in use by another program</source>
        <translation>{0}: in use by another program</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="74"/>
        <source>{0}: disk quota exceeded</source>
        <translation>{0}: disk quota exceeded</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_text.py" line="109"/>
        <source> (expected {0})</source>
        <translation> (expected {0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="18"/>
        <source>axis &apos;{0}&apos; is not solved</source>
        <extracomment>Source file of the core -&gt; the templates of the Notes it makes.</extracomment>
        <translation>axis &apos;{0}&apos; is not solved</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="21"/>
        <location filename="../../calib_gui/core_notes.py" line="63"/>
        <location filename="../../calib_gui/core_notes.py" line="67"/>
        <location filename="../../calib_gui/core_notes.py" line="80"/>
        <location filename="../../calib_gui/core_notes.py" line="118"/>
        <source>cannot be solved</source>
        <translation>cannot be solved</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="22"/>
        <source>the circle fit fails near the data: no uncertainty</source>
        <translation>the circle fit fails near the data: no uncertainty</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="25"/>
        <source>{0}: consistent (chi2 {1:.1f} / {2} dof, limit {3:.1f})</source>
        <translation>{0}: consistent (chi2 {1:.1f} / {2} dof, limit {3:.1f})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="26"/>
        <source>{0}: inconsistent (chi2 {1:.1f} / {2} dof, limit {3:.1f})</source>
        <translation>{0}: inconsistent (chi2 {1:.1f} / {2} dof, limit {3:.1f})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="27"/>
        <source>{0}: no redundant touches: the fit cannot be tested</source>
        <translation>{0}: no redundant touches: the fit cannot be tested</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="28"/>
        <source>{0}: no single touch explains it (more than one bad touch, or touch_sigma too small)</source>
        <translation>{0}: no single touch explains it (more than one bad touch, or touch_sigma too small)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="29"/>
        <source>{0}: {1} is the outlier (without it chi2 {2:.1f} / {3} dof)</source>
        <translation>{0}: {1} is the outlier (without it chi2 {2:.1f} / {3} dof)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="32"/>
        <source>{0}: {1} is the outlier: a typing slip explains it (without {2} the rest would fit too, but no slip explains them as well)</source>
        <translation>{0}: {1} is the outlier: a typing slip explains it (without {2} the rest would fit too, but no slip explains them as well)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="33"/>
        <source>{0}: {1}: touch one of them again</source>
        <translation>{0}: {1}: touch one of them again</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="40"/>
        <source>(not predictable)</source>
        <translation>(not predictable)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="43"/>
        <source>axis &apos;{0}&apos;: feature &apos;{1}&apos; is only {2:.3g} {3} from the axis: use a feature about {4:.3g} {3} out: the direction sigma drops from {5} to {6} {7}</source>
        <translation>axis &apos;{0}&apos;: feature &apos;{1}&apos; is only {2:.3g} {3} from the axis: use a feature about {4:.3g} {3} out: the direction sigma drops from {5} to {6} {7}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="44"/>
        <source>axis &apos;{0}&apos;: its touches span only {1:.3g} {2} of its travel: touch at {3:.3g} {2} too (if the axis reaches it): the direction sigma drops from {4} to {5} {6}</source>
        <translation>axis &apos;{0}&apos;: its touches span only {1:.3g} {2} of its travel: touch at {3:.3g} {2} too (if the axis reaches it): the direction sigma drops from {4} to {5} {6}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="45"/>
        <source>axis &apos;{0}&apos;: its touches span only {1}: touch at {2} too (if the axis reaches it): the origin sigma across the axis drops from {3} to {4} {5}</source>
        <translation>axis &apos;{0}&apos;: its touches span only {1}: touch at {2} too (if the axis reaches it): the origin sigma across the axis drops from {3} to {4} {5}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="46"/>
        <source>axis &apos;{0}&apos;: touches at {1} and {2} are nearly the same joint value: move the one at {2} to {3}: the origin sigma across the axis goes from {4} to {5} {6}</source>
        <translation>axis &apos;{0}&apos;: touches at {1} and {2} are nearly the same joint value: move the one at {2} to {3}: the origin sigma across the axis goes from {4} to {5} {6}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="47"/>
        <source>badly spread</source>
        <translation>badly spread</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="48"/>
        <source>nearly on one line</source>
        <translation>nearly on one line</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="50"/>
        <source>pair {0}-{1}: the touched points are {2} (rotation condition number {3:.3g}): touch a point about {4:.3g} {5} off the line, near ({6}) in {0}&apos;s base: the rotation sigma drops from {7} to {8} {9}</source>
        <translation>pair {0}-{1}: the touched points are {2} (rotation condition number {3:.3g}): touch a point about {4:.3g} {5} off the line, near ({6}) in {0}&apos;s base: the rotation sigma drops from {7} to {8} {9}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="55"/>
        <source>no tolerance and no sigma</source>
        <translation>no tolerance and no sigma</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="56"/>
        <source>not computed</source>
        <translation>not computed</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="59"/>
        <source>|deviation| &lt;= 3 sigma (no tolerance given)</source>
        <translation>|deviation| &lt;= 3 sigma (no tolerance given)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="60"/>
        <source>|deviation| &lt;= {0:g} (tolerance)</source>
        <translation>|deviation| &lt;= {0:g} (tolerance)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="69"/>
        <location filename="../../calib_gui/core_notes.py" line="88"/>
        <source>plan &apos;{0}&apos;: touch sigma must be positive, got {1:g}</source>
        <translation>plan &apos;{0}&apos;: touch sigma must be positive, got {1:g}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="70"/>
        <location filename="../../calib_gui/core_notes.py" line="89"/>
        <source>plan &apos;{0}&apos;: {1}</source>
        <translation>plan &apos;{0}&apos;: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="76"/>
        <source>unknown point pattern &apos;{0}&apos; (use paper, box, plane or line)</source>
        <translation>unknown point pattern &apos;{0}&apos; (use paper, box, plane or line)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="84"/>
        <source>plan &apos;{0}&apos; has {1} axis entries, the layout has {2} axes</source>
        <translation>plan &apos;{0}&apos; has {1} axis entries, the layout has {2} axes</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="85"/>
        <source>plan &apos;{0}&apos;: axis &apos;{1}&apos; feature radius must be positive, got {2:g}</source>
        <translation>plan &apos;{0}&apos;: axis &apos;{1}&apos; feature radius must be positive, got {2:g}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="86"/>
        <source>plan &apos;{0}&apos;: fit &apos;{1}&apos; reports no uncertainty</source>
        <translation>plan &apos;{0}&apos;: fit &apos;{1}&apos; reports no uncertainty</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="87"/>
        <source>plan &apos;{0}&apos;: only {1} of {2} axes can be solved</source>
        <translation>plan &apos;{0}&apos;: only {1} of {2} axes can be solved</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="98"/>
        <source>angles: expected numbers like -30,0,30,60 or a range like -30..60:4, got &apos;{0}&apos;</source>
        <translation>angles: expected numbers like -30,0,30,60 or a range like -30..60:4, got &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="99"/>
        <source>plan &apos;{0}&apos;: expected {1} angle lists separated by &apos;/&apos;, got {2}</source>
        <translation>plan &apos;{0}&apos;: expected {1} angle lists separated by &apos;/&apos;, got {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="100"/>
        <source>plan &apos;{0}&apos;: radius after &apos;@&apos; must be a number, got &apos;{1}&apos;</source>
        <translation>plan &apos;{0}&apos;: radius after &apos;@&apos; must be a number, got &apos;{1}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="106"/>
        <source>track plan &apos;{0}&apos;: touch sigma must be positive, got {1:g}</source>
        <translation>track plan &apos;{0}&apos;: touch sigma must be positive, got {1:g}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="107"/>
        <source>track plan &apos;{0}&apos;: {1}</source>
        <translation>track plan &apos;{0}&apos;: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="112"/>
        <source>residuals too large</source>
        <translation>residuals too large</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="113"/>
        <source>residuals too small</source>
        <translation>residuals too small</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="114"/>
        <source>too few redundant touches</source>
        <translation>too few redundant touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="115"/>
        <source>too few redundant touches ({0} at dof {1})</source>
        <translation>too few redundant touches ({0} at dof {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="122"/>
        <source>columns swapped</source>
        <translation>columns swapped</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="123"/>
        <source>decimal point shifted</source>
        <translation>decimal point shifted</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="125"/>
        <source>one digit off</source>
        <translation>one digit off</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="126"/>
        <source>sign slip</source>
        <translation>sign slip</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="129"/>
        <source>two digits swapped</source>
        <translation>two digits swapped</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="130"/>
        <source>{0} (or {1})</source>
        <translation>{0} (or {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="131"/>
        <source>{0} +- {1}</source>
        <translation>{0} +- {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="132"/>
        <source>{0} {1}</source>
        <translation>{0} {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="133"/>
        <source>{0} {1}: typed {2} {3}, the touched point fits {4} {3}: {5}?</source>
        <translation>{0} {1}: typed {2} {3}, the touched point fits {4} {3}: {5}?</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="134"/>
        <source>{0} {1}: typed {2}, the other touches say {3}: {4}?</source>
        <translation>{0} {1}: typed {2}, the other touches say {3}: {4}?</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="148"/>
        <source>inconsistent: loop misses by {0} {1} against {2} expected; do not load</source>
        <translation>inconsistent: loop misses by {0} {1} against {2} expected; do not load</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="149"/>
        <source>inconsistent: residuals {0} {1} against {2} expected; do not load</source>
        <translation>inconsistent: residuals {0} {1} against {2} expected; do not load</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="150"/>
        <source>inconsistent: {0}; do not load</source>
        <translation>inconsistent: {0}; do not load</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="151"/>
        <source>loop {0} does not close: {1} {2} at the working point (expected {3}; chi2 {4:.1f} / {5} dof)</source>
        <translation>loop {0} does not close: {1} {2} at the working point (expected {3}; chi2 {4:.1f} / {5} dof)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="152"/>
        <source>{0}: failed: {1}</source>
        <translation>{0}: failed: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="153"/>
        <source>{0}; did you mean: {1}</source>
        <translation>{0}; did you mean: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="154"/>
        <source>{0}; nominal check failed: {1}</source>
        <translation>{0}; nominal check failed: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="159"/>
        <source>point: expected 3 finite numbers X Y Z</source>
        <translation>point: expected 3 finite numbers X Y Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="160"/>
        <source>positioner &apos;{0}&apos; has no solved measurement by &apos;{1}&apos; (measured by: {2})</source>
        <translation>positioner &apos;{0}&apos; has no solved measurement by &apos;{1}&apos; (measured by: {2})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="161"/>
        <source>positioner &apos;{0}&apos; has {1} axes, got {2} joint values</source>
        <translation>positioner &apos;{0}&apos; has {1} axes, got {2} joint values</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="162"/>
        <source>positioner &apos;{0}&apos; is measured by {1}, not connected to the world &apos;{2}&apos; by any solved pair</source>
        <translation>positioner &apos;{0}&apos; is measured by {1}, not connected to the world &apos;{2}&apos; by any solved pair</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="163"/>
        <source>positioner &apos;{0}&apos; is not in the session (positioners: {1})</source>
        <translation>positioner &apos;{0}&apos; is not in the session (positioners: {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="164"/>
        <source>positioner &apos;{0}&apos; is not solved</source>
        <translation>positioner &apos;{0}&apos; is not solved</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="165"/>
        <source>positioner &apos;{0}&apos; is not solved ({1})</source>
        <translation>positioner &apos;{0}&apos; is not solved ({1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="166"/>
        <source>positioner &apos;{0}&apos;: joint values must be finite numbers</source>
        <translation>positioner &apos;{0}&apos;: joint values must be finite numbers</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="167"/>
        <source>positioner &apos;{0}&apos;: {1}</source>
        <translation>positioner &apos;{0}&apos;: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="168"/>
        <source>robot &apos;{0}&apos; is not connected to the world &apos;{1}&apos; by any solved pair</source>
        <translation>robot &apos;{0}&apos; is not connected to the world &apos;{1}&apos; by any solved pair</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="169"/>
        <source>robot &apos;{0}&apos; is not on a solved track: it has no track value</source>
        <translation>robot &apos;{0}&apos; is not on a solved track: it has no track value</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="170"/>
        <source>robot TCP: expected 3 finite numbers X Y Z</source>
        <translation>robot TCP: expected 3 finite numbers X Y Z</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="171"/>
        <source>unknown robot &apos;{0}&apos; (robots are: {1})</source>
        <translation>unknown robot &apos;{0}&apos; (robots are: {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="174"/>
        <source>loop {0} does not close: {1:.3g} {2} at the working point, {3:.3g} {2} expected (chi2 {4:.1f}, {5} dof){6}</source>
        <translation>loop {0} does not close: {1:.3g} {2} at the working point, {3:.3g} {2} expected (chi2 {4:.1f}, {5} dof){6}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="175"/>
        <source>robot &apos;{0}&apos; is not connected to the world &apos;{1}&apos; by any solved pair: its base is unknown</source>
        <translation>robot &apos;{0}&apos; is not connected to the world &apos;{1}&apos; by any solved pair: its base is unknown</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="178"/>
        <source>positioner &apos;{0}&apos; measured by {1} has no covariance (fit &apos;{2}&apos;): left out of the network fit (use fit known_angles)</source>
        <translation>positioner &apos;{0}&apos; measured by {1} has no covariance (fit &apos;{2}&apos;): left out of the network fit (use fit known_angles)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="179"/>
        <source>positioner &apos;{0}&apos; measured by {1}: axis &apos;{2}&apos; is built on feature &apos;{3}&apos;, the measurement by {4} on &apos;{5}&apos;: their axis-1 frames differ, so it is left out of the network fit</source>
        <translation>positioner &apos;{0}&apos; measured by {1}: axis &apos;{2}&apos; is built on feature &apos;{3}&apos;, the measurement by {4} on &apos;{5}&apos;: their axis-1 frames differ, so it is left out of the network fit</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="180"/>
        <source>positioner &apos;{0}&apos; measured by {1}: its first solved axis differs from the measurement by {2}: left out of the network fit</source>
        <translation>positioner &apos;{0}&apos; measured by {1}: its first solved axis differs from the measurement by {2}: left out of the network fit</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="183"/>
        <source>a rigid transform needs 3 non-collinear points</source>
        <translation>a rigid transform needs 3 non-collinear points</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="184"/>
        <source>pair {0}-{1} needs at least {2} enabled touches, got {3} ({4})</source>
        <translation>pair {0}-{1} needs at least {2} enabled touches, got {3} ({4})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="185"/>
        <source>the paper&apos;s method needs P1..P4</source>
        <translation>the paper&apos;s method needs P1..P4</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="186"/>
        <source>the paper&apos;s method uses only the first 4 touches ({0}); least_squares would use all {1}</source>
        <translation>the paper&apos;s method uses only the first 4 touches ({0}); least_squares would use all {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="187"/>
        <location filename="../../calib_gui/core_notes.py" line="199"/>
        <location filename="../../calib_gui/core_notes.py" line="208"/>
        <source>touch is incomplete and was left out of the fit</source>
        <translation>touch is incomplete and was left out of the fit</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="190"/>
        <source>all touches of axis &apos;{0}&apos; are at one {1} value ({2:g} {3}): the axis must turn between touches</source>
        <translation>all touches of axis &apos;{0}&apos; are at one {1} value ({2:g} {3}): the axis must turn between touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="191"/>
        <source>all touches of linear axis &apos;{0}&apos; are at one {1} value ({2:g} {3}): the axis must move between touches</source>
        <translation>all touches of linear axis &apos;{0}&apos; are at one {1} value ({2:g} {3}): the axis must move between touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="192"/>
        <source>axis &apos;{0}&apos; cannot be placed at home: its touches are at {1} != 0 and axis &apos;{1}&apos; is not solved</source>
        <translation>axis &apos;{0}&apos; cannot be placed at home: its touches are at {1} != 0 and axis &apos;{1}&apos; is not solved</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="193"/>
        <source>axis &apos;{0}&apos; needs at least 3 enabled touches, got {1}</source>
        <translation>axis &apos;{0}&apos; needs at least 3 enabled touches, got {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="194"/>
        <source>axis &apos;{0}&apos; needs touches at 3 or more different {1} values, got {2}</source>
        <translation>axis &apos;{0}&apos; needs touches at 3 or more different {1} values, got {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="195"/>
        <source>axis &apos;{0}&apos;: fit &apos;circle&apos; needs 3 touches of feature &apos;{1}&apos;, got {2}</source>
        <translation>axis &apos;{0}&apos;: fit &apos;circle&apos; needs 3 touches of feature &apos;{1}&apos;, got {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="196"/>
        <source>axis {0} of {1} is not calibrated: its joint value must be 0</source>
        <translation>axis {0} of {1} is not calibrated: its joint value must be 0</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="197"/>
        <source>fit &apos;circle&apos; has no linear axes: use known_angles</source>
        <translation>fit &apos;circle&apos; has no linear axes: use known_angles</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="198"/>
        <source>positioner &apos;{0}&apos; could not be fitted: {1}</source>
        <translation>positioner &apos;{0}&apos; could not be fitted: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="200"/>
        <source>touches of axis &apos;{0}&apos;</source>
        <translation>touches of axis &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="203"/>
        <source>all touches of the track of robot &apos;{0}&apos; are at one track value ({1:g} {2}): the track must move between touches</source>
        <translation>all touches of the track of robot &apos;{0}&apos; are at one track value ({1:g} {2}): the track must move between touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="204"/>
        <source>pair {0}-{1} needs at least 3 enabled touches, got {2} (a rigid transform needs 3 non-collinear points)</source>
        <translation>pair {0}-{1} needs at least 3 enabled touches, got {2} (a rigid transform needs 3 non-collinear points)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="205"/>
        <source>pair {0}-{1}: a slave on a track needs method least_squares</source>
        <translation>pair {0}-{1}: a slave on a track needs method least_squares</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="206"/>
        <source>pair {0}-{1}: the slave&apos;s track is not determined: touch at 2 or more track values, or add a &apos;tracks&apos; entry for robot &apos;{1}&apos;</source>
        <translation>pair {0}-{1}: the slave&apos;s track is not determined: touch at 2 or more track values, or add a &apos;tracks&apos; entry for robot &apos;{1}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="207"/>
        <source>pair {0}-{1}: the touches do not determine the slave&apos;s base and its track</source>
        <translation>pair {0}-{1}: the touches do not determine the slave&apos;s base and its track</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="209"/>
        <source>track of robot &apos;{0}&apos; needs at least {1} enabled touches, got {2}</source>
        <translation>track of robot &apos;{0}&apos; needs at least {1} enabled touches, got {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="319"/>
        <source>P4 lies on the normal through the centre of P1..P3: X is undefined</source>
        <translation>P4 lies on the normal through the centre of P1..P3: X is undefined</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="320"/>
        <source>master and slave point counts differ ({0} vs {1})</source>
        <translation>master and slave point counts differ ({0} vs {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="321"/>
        <source>the three touches</source>
        <translation>the three touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="322"/>
        <source>the touches</source>
        <translation>the touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="90"/>
        <location filename="../../calib_gui/core_notes.py" line="104"/>
        <location filename="../../calib_gui/core_notes.py" line="323"/>
        <source>touches</source>
        <translation>touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="30"/>
        <source>{0}: {1} is the outlier (without it chi2 {2:.1f} / {3} dof; without {4} the rest would fit too, but with chi2 {5:.1f} or more)</source>
        <translation>{0}: {1} is the outlier (without it chi2 {2:.1f} / {3} dof; without {4} the rest would fit too, but with chi2 {5:.1f} or more)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="31"/>
        <source>{0}: {1} is the outlier, but without it the rest is still inconsistent (chi2 {2:.1f} / {3} dof, limit {4:.1f}): another touch may be off too, or touch_sigma is too small</source>
        <translation>{0}: {1} is the outlier, but without it the rest is still inconsistent (chi2 {2:.1f} / {3} dof, limit {4:.1f}): another touch may be off too, or touch_sigma is too small</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="36"/>
        <source>one more point near ({0}) in {1}&apos;s base would tell which</source>
        <translation>one more point near ({0}) in {1}&apos;s base would tell which</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="37"/>
        <source>one more touch of axis &apos;{0}&apos; at {1} would tell which</source>
        <translation>one more touch of axis &apos;{0}&apos; at {1} would tell which</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="41"/>
        <source>any size</source>
        <translation>any size</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="49"/>
        <source>pair {0}-{1}: a slip of up to {2:.3g} {3} along {4} in a reading of {5} passes the test unseen (a tens digit typed wrong there is not found): touch a point about {6:.3g} {3} off along {4}, near ({7}) in {0}&apos;s base: then a slip hides only up to {8:.3g} {3}</source>
        <translation>pair {0}-{1}: a slip of up to {2:.3g} {3} along {4} in a reading of {5} passes the test unseen (a tens digit typed wrong there is not found): touch a point about {6:.3g} {3} off along {4}, near ({7}) in {0}&apos;s base: then a slip hides only up to {8:.3g} {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="51"/>
        <source>up to {0:.3g} {1}</source>
        <translation>up to {0:.3g} {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="52"/>
        <source>{0}; touch at {1} too (if the axis reaches it): then a slip of {2:.2g} {3} or more is named</source>
        <translation>{0}; touch at {1} too (if the axis reaches it): then a slip of {2:.2g} {3} or more is named</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="57"/>
        <source>{0}.tolerance.{1}: must be a positive number, got {2!r}; ignored</source>
        <translation>{0}.tolerance.{1}: must be a positive number, got {2!r}; ignored</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="58"/>
        <source>{0}.tolerance: expected a mapping of quantity: tolerance, ignored</source>
        <translation>{0}.tolerance: expected a mapping of quantity: tolerance, ignored</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="64"/>
        <source>the fit already leaves out {0}, and without this touch too the rest cannot be solved</source>
        <translation>the fit already leaves out {0}, and without this touch too the rest cannot be solved</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="68"/>
        <source>error at 1 m (mm)</source>
        <translation>error at 1 m (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="71"/>
        <source>points</source>
        <translation>points</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="72"/>
        <source>rotation (deg)</source>
        <translation>rotation (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="73"/>
        <source>rotation condition number</source>
        <translation>rotation condition number</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="74"/>
        <source>translation at centroid (mm)</source>
        <translation>translation at centroid (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="75"/>
        <source>translation at working point (mm)</source>
        <translation>translation at working point (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="79"/>
        <source>axis angle (deg)</source>
        <translation>axis angle (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="81"/>
        <source>frame rotation (deg)</source>
        <translation>frame rotation (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="82"/>
        <source>frame translation (mm)</source>
        <translation>frame translation (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="83"/>
        <source>link length (mm)</source>
        <translation>link length (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="91"/>
        <source>{0} direction (deg)</source>
        <translation>{0} direction (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="92"/>
        <source>{0} origin across (mm)</source>
        <translation>{0} origin across (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="93"/>
        <source>{0} origin along (mm)</source>
        <translation>{0} origin along (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="94"/>
        <location filename="../../calib_gui/dialogs/plan_pages.py" line="73"/>
        <source>{0} radius (mm)</source>
        <translation>{0} radius (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="95"/>
        <source>{0} scale</source>
        <translation>{0} scale</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="103"/>
        <source>base error from the travel at {0:g} mm (mm)</source>
        <translation>base error from the travel at {0:g} mm (mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="105"/>
        <source>track direction (deg)</source>
        <translation>track direction (deg)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="108"/>
        <source>track scale (ppm)</source>
        <translation>track scale (ppm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="128"/>
        <location filename="../../calib_gui/panels/verdict.py" line="49"/>
        <source>track</source>
        <translation>track</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="135"/>
        <source>{0} {1}{2}</source>
        <translation>{0} {1}{2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="138"/>
        <source>degrees</source>
        <translation>degrees</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="139"/>
        <source>every joint value is within +-2*pi (arcs of a few degrees)</source>
        <translation>every joint value is within +-2*pi (arcs of a few degrees)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="140"/>
        <source>joint values up to {0:.4g} exceed 2*pi</source>
        <translation>joint values up to {0:.4g} exceed 2*pi</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="141"/>
        <source>lengths look like m but the session says mm: every coordinate is within {0:.3g} mm, implausible for a robot cell (a reach of less than {1:g} mm)</source>
        <translation>lengths look like m but the session says mm: every coordinate is within {0:.3g} mm, implausible for a robot cell (a reach of less than {1:g} mm)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="142"/>
        <source>lengths look like mm but the session says {0}: coordinates reach {1:,.0f} {0} ({2:,.0f} m), implausible for a robot cell (&gt; {3:g} m)</source>
        <translation>lengths look like mm but the session says {0}: coordinates reach {1:,.0f} {0} ({2:,.0f} m), implausible for a robot cell (&gt; {3:g} m)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="143"/>
        <source>lengths look like mm but the session says {0}: coordinates reach {1:,.0f} {0}, implausible for a robot cell (&gt; {2:g} m)</source>
        <translation>lengths look like mm but the session says {0}: coordinates reach {1:,.0f} {0}, implausible for a robot cell (&gt; {2:g} m)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="144"/>
        <source>radians</source>
        <translation>radians</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="145"/>
        <source>{0}: joint values look like {1} but the session says {2} ({3}): refit with {4} is consistent (chi2 {5:.0f} / {6})</source>
        <translation>{0}: joint values look like {1} but the session says {2} ({3}): refit with {4} is consistent (chi2 {5:.0f} / {6})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="212"/>
        <source>-name &quot;...&quot; or a SECTION: line</source>
        <translation>-name &quot;...&quot; or a SECTION: line</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="213"/>
        <source>-{0} of {1!r} is {2!r}</source>
        <translation>-{0} of {1!r} is {2!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="214"/>
        <source>ROBOT: or SINGLE: instances</source>
        <translation>ROBOT: or SINGLE: instances</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="215"/>
        <source>a first line like MOC:CFG_1.0:6:0::</source>
        <translation>a first line like MOC:CFG_1.0:6:0::</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="216"/>
        <source>a number</source>
        <translation>a number</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="217"/>
        <source>base frame of {0!r} has a zero quaternion</source>
        <translation>base frame of {0!r} has a zero quaternion</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="218"/>
        <location filename="../../calib_gui/core_notes.py" line="259"/>
        <location filename="../../calib_gui/core_notes.py" line="278"/>
        <location filename="../../calib_gui/core_notes.py" line="285"/>
        <source>cannot read {0!r}</source>
        <translation>cannot read {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="219"/>
        <source>not a cfg file</source>
        <translation>not a cfg file</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="221"/>
        <source>u0..u3 not all 0</source>
        <translation>u0..u3 not all 0</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="222"/>
        <source>wobjdata {0} cannot be read</source>
        <translation>wobjdata {0} cannot be read</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="225"/>
        <source>$config.dat/$machine.dat, MOC.cfg, a RAPID module, a TP .LS, UFRAME.CND or a .script</source>
        <translation>$config.dat/$machine.dat, MOC.cfg, a RAPID module, a TP .LS, UFRAME.CND or a .script</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="226"/>
        <source>PR[m,1..6]=value lines</source>
        <translation>PR[m,1..6]=value lines</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="227"/>
        <source>SYSFRAME.VA is a listing the controller does not load (it loads SYSFRAME.SV)</source>
        <translation>SYSFRAME.VA is a listing the controller does not load (it loads SYSFRAME.SV)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="228"/>
        <source>a TP program from fanuc.write_program to set the frames</source>
        <translation>a TP program from fanuc.write_program to set the frames</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="229"/>
        <source>a frame in the file</source>
        <translation>a frame in the file</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="230"/>
        <source>no frame {0!r} to patch</source>
        <translation>no frame {0!r} to patch</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="231"/>
        <source>not a controller file BaseCal reads</source>
        <translation>not a controller file BaseCal reads</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="232"/>
        <source>{0} is not set element by element; cannot patch it in place</source>
        <translation>{0} is not set element by element; cannot patch it in place</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="235"/>
        <source>frame</source>
        <translation>frame</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="236"/>
        <source>names that differ after the controller&apos;s rules</source>
        <translation>names that differ after the controller&apos;s rules</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="237"/>
        <source>no frame found</source>
        <translation>no frame found</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="238"/>
        <source>no free {0} left for {1!r}</source>
        <translation>no free {0} left for {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="239"/>
        <source>one frame per {0}</source>
        <translation>one frame per {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="240"/>
        <source>one {0} per name</source>
        <translation>one {0} per name</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="241"/>
        <source>{0} name {1!r} is given twice</source>
        <translation>{0} name {1!r} is given twice</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="242"/>
        <source>{0} {1!r} would stand for both {2!r} and {3!r}</source>
        <translation>{0} {1!r} would stand for both {2!r} and {3!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="243"/>
        <source>{0} {1} for {2!r} is out of range</source>
        <translation>{0} {1} for {2!r} is out of range</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="244"/>
        <source>{0} {1} is given twice</source>
        <translation>{0} {1} is given twice</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="245"/>
        <source>{0} {1}..{2}</source>
        <translation>{0} {1}..{2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="248"/>
        <source>$MNUFRAME elements with X: Y: Z: / W: P: R:</source>
        <translation>$MNUFRAME elements with X: Y: Z: / W: P: R:</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="249"/>
        <source>$MNUFRAME[{0},{1}]: lines out of order</source>
        <translation>$MNUFRAME[{0},{1}]: lines out of order</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="250"/>
        <source>/PROG and /MN sections</source>
        <translation>/PROG and /MN sections</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="251"/>
        <source>PR[{0},1..6] or PR[{0}]=P[n] before it</source>
        <translation>PR[{0},1..6] or PR[{0}]=P[n] before it</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="252"/>
        <source>PR[{0},{1}] is not a Cartesian element</source>
        <translation>PR[{0},{1}] is not a Cartesian element</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="253"/>
        <source>P[{0}] is not in /POS</source>
        <translation>P[{0}] is not in /POS</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="254"/>
        <source>UFRAME[n]=PR[m] in /MN</source>
        <translation>UFRAME[n]=PR[m] in /MN</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="255"/>
        <source>UFRAME[{0}] does not exist on this controller</source>
        <translation>UFRAME[{0}] does not exist on this controller</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="256"/>
        <source>UFRAME[{0}] is set from PR[{1}], which the program does not set</source>
        <translation>UFRAME[{0}] is set from PR[{1}], which the program does not set</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="257"/>
        <source>X: Y: Z: then W: P: R:</source>
        <translation>X: Y: Z: then W: P: R:</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="258"/>
        <source>a Cartesian P[n] in /POS</source>
        <translation>a Cartesian P[n] in /POS</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="260"/>
        <source>no $MNUFRAME array</source>
        <translation>no $MNUFRAME array</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="261"/>
        <source>not a TP program</source>
        <translation>not a TP program</translation>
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
        <translation>MACHINE_DEF ROOT and $ETk_TA1KR</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="266"/>
        <source>MACHINE_DEF[{0}] is out of range</source>
        <translation>MACHINE_DEF[{0}] is out of range</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="267"/>
        <source>missing {0}</source>
        <translation>missing {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="268"/>
        <source>more than 6 external axes</source>
        <translation>more than 6 external axes</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="269"/>
        <source>more than 6 external kinematics</source>
        <translation>more than 6 external kinematics</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="271"/>
        <source>{0} has no ROOT frame</source>
        <translation>{0} has no ROOT frame</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="272"/>
        <source>{0} is not a braced aggregate</source>
        <translation>{0} is not a braced aggregate</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="273"/>
        <source>{0}, MACHINE_DEF, $ROBROOT or FRAME $ETk_.. lines</source>
        <translation>{0}, MACHINE_DEF, $ROBROOT or FRAME $ETk_.. lines</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="275"/>
        <source>{0}: cannot read {1!r} as a frame</source>
        <translation>{0}: cannot read {1!r} as a frame</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="279"/>
        <source>pose {0} does not have six numbers</source>
        <translation>pose {0} does not have six numbers</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="282"/>
        <source>////BUSER x,y,z,rx,ry,rz after //UFRAME n</source>
        <translation>////BUSER x,y,z,rx,ry,rz after //UFRAME n</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="283"/>
        <source>//UFRAME n blocks</source>
        <translation>//UFRAME n blocks</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="284"/>
        <source>//UFRAME {0} has no ////BUSER line</source>
        <translation>//UFRAME {0} has no ////BUSER line</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="286"/>
        <source>no //UFRAME block</source>
        <translation>no //UFRAME block</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="289"/>
        <source>controller files withheld: the calibration is marked FAIL ({0}); {1} file(s) not written (force writes them with the FAIL header)</source>
        <translation>controller files withheld: the calibration is marked FAIL ({0}); {1} file(s) not written (force writes them with the FAIL header)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="290"/>
        <source>report.pdf not written: no PDF renderer installed (entry point &apos;pdf&apos; in group {0}); report.html has the same record</source>
        <translation>report.pdf not written: no PDF renderer installed (entry point &apos;pdf&apos; in group {0}); report.html has the same record</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="291"/>
        <source>report.pdf not written: the PDF renderer could not be loaded ({0}: {1})</source>
        <translation>report.pdf not written: the PDF renderer could not be loaded ({0}: {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="292"/>
        <source>report.pdf not written: the renderer produced no file</source>
        <translation>report.pdf not written: the renderer produced no file</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="293"/>
        <source>report.pdf not written: {0}: {1}</source>
        <translation>report.pdf not written: {0}: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="294"/>
        <source>snapshot ignored: {0}</source>
        <translation>snapshot ignored: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="295"/>
        <source>{0}: cannot create export folder: it exists and is not a folder</source>
        <translation>{0}: cannot create export folder: it exists and is not a folder</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="296"/>
        <source>{0}: cannot create export folder: it is a link to {1!r}, which does not exist (share not mounted?)</source>
        <translation>{0}: cannot create export folder: it is a link to {1!r}, which does not exist (share not mounted?)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="297"/>
        <source>{0}: cannot create export folder: {1}</source>
        <translation>{0}: cannot create export folder: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="298"/>
        <source>{0}: cannot create export folder: {1} bundles named {2} already exist</source>
        <translation>{0}: cannot create export folder: {1} bundles named {2} already exist</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="299"/>
        <source>{0}: cannot write export: {1}</source>
        <translation>{0}: cannot write export: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="302"/>
        <source>$config.dat, MOC.cfg, a RAPID module, a TP .LS, UFRAME.CND or a .script</source>
        <translation>$config.dat, MOC.cfg, a RAPID module, a TP .LS, UFRAME.CND or a .script</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="303"/>
        <source>--map {0!r}: expected NEW=OLD (a frame name or key of the calibration = a key or name in the backup)</source>
        <translation>--map {0!r}: expected NEW=OLD (a frame name or key of the calibration = a key or name in the backup)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="304"/>
        <source>FANUC {0}: {1} user frames, {2} frame(s) left out: {3}</source>
        <translation>FANUC {0}: {1} user frames, {2} frame(s) left out: {3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="305"/>
        <source>no controller file with frames in this folder</source>
        <translation>no controller file with frames in this folder</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="306"/>
        <source>no such file or folder</source>
        <translation>no such file or folder</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="307"/>
        <source>not patched: {0}</source>
        <translation>not patched: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="308"/>
        <source>{0}: --map {1}={2}: no frame {2!r} in the file (frames: {3})</source>
        <translation>{0}: --map {1}={2}: no frame {2!r} in the file (frames: {3})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="309"/>
        <source>{0}: compared only (SYSFRAME.VA is a listing; load the TP program from the bundle)</source>
        <translation>{0}: compared only (SYSFRAME.VA is a listing; load the TP program from the bundle)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="310"/>
        <source>{0}: nothing matched, not patched</source>
        <translation>{0}: nothing matched, not patched</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="311"/>
        <source>{0}: read back {1} frames, wrote {2}</source>
        <translation>{0}: read back {1} frames, wrote {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="312"/>
        <source>{0}: robot {1!r} has no {2} frames (robots: {3})</source>
        <translation>{0}: robot {1!r} has no {2} frames (robots: {3})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="313"/>
        <source>{0}: the calibration has no frame for a {1} {2} file</source>
        <translation>{0}: the calibration has no frame for a {1} {2} file</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="314"/>
        <source>{0}: whose controller is this backup from? give --robot (robots: {1})</source>
        <translation>{0}: whose controller is this backup from? give --robot (robots: {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="315"/>
        <source>{0}:{1}: {2} reads back differently from what was written</source>
        <translation>{0}:{1}: {2} reads back differently from what was written</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="316"/>
        <source>{0}:{1}: {2} {3!r} is patched with {4} (matched by number: check it is that frame, or --map another)</source>
        <translation>{0}:{1}: {2} {3!r} is patched with {4} (matched by number: check it is that frame, or --map another)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="324"/>
        <source>{0} are collinear (spread {1:.3g} across a line {2:.3g} long): a circle or frame needs points off the line</source>
        <translation>{0} are collinear (spread {1:.3g} across a line {2:.3g} long): a circle or frame needs points off the line</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="327"/>
        <source>cannot save: {0}</source>
        <translation>cannot save: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="330"/>
        <source>no touch of the writer&apos;s form at offset {0}</source>
        <translation>no touch of the writer&apos;s form at offset {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="333"/>
        <source>a list or mapping</source>
        <translation>a list or mapping</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="334"/>
        <source>line {0}: &apos;{1}&apos; is not a finite number</source>
        <translation>line {0}: &apos;{1}&apos; is not a finite number</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="338"/>
        <source>&apos;{0}&apos; cannot be converted to {1}</source>
        <translation>&apos;{0}&apos; cannot be converted to {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="339"/>
        <source>&apos;{0}&apos; is not a number (an axis letter only goes in an X, Y or Z column)</source>
        <translation>&apos;{0}&apos; is not a number (an axis letter only goes in an X, Y or Z column)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="340"/>
        <source>&apos;{0}&apos; is not part of a pose</source>
        <translation>&apos;{0}&apos; is not part of a pose</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="341"/>
        <source>&apos;{0}&apos;: typed {1} into the {2} column</source>
        <translation>&apos;{0}&apos;: typed {1} into the {2} column</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="342"/>
        <source>mixed length units in one pose</source>
        <translation>mixed length units in one pose</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="343"/>
        <source>no [x,y,z] in the robtarget</source>
        <translation>no [x,y,z] in the robtarget</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="344"/>
        <source>orientation quaternion</source>
        <translation>orientation quaternion</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="345"/>
        <source>pose: unknown value &apos;{0}&apos; (expected X Y Z and rotation A B C)</source>
        <translation>pose: unknown value &apos;{0}&apos; (expected X Y Z and rotation A B C)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="346"/>
        <source>pose: {0} missing</source>
        <translation>pose: {0} missing</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="347"/>
        <source>rotation</source>
        <translation>rotation</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="348"/>
        <source>rotation A B C</source>
        <translation>rotation A B C</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="349"/>
        <source>the robtarget&apos;s position has {0} values, expected 3</source>
        <translation>the robtarget&apos;s position has {0} values, expected 3</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="350"/>
        <source>{0} ({1}) ignored: a touch is a position only</source>
        <translation>{0} ({1}) ignored: a touch is a position only</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="351"/>
        <source>{0} appears twice</source>
        <translation>{0} appears twice</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="354"/>
        <source>&apos;{0}&apos; is not a finite number</source>
        <translation>&apos;{0}&apos; is not a finite number</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="355"/>
        <source>&apos;{0}&apos; is not a number</source>
        <translation>&apos;{0}&apos; is not a number</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="356"/>
        <source>&apos;{0}&apos; is not a number (use one decimal mark, no thousands separators)</source>
        <translation>&apos;{0}&apos; is not a number (use one decimal mark, no thousands separators)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="357"/>
        <location filename="../../calib_gui/core_notes.py" line="383"/>
        <source>cannot read: {0}</source>
        <translation>cannot read: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="358"/>
        <source>column &apos;{0}&apos; takes no unit</source>
        <translation>column &apos;{0}&apos; takes no unit</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="359"/>
        <source>expected true or false, got &apos;{0}&apos;</source>
        <translation>expected true or false, got &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="360"/>
        <source>expected {0} columns ({1!r}-separated), got {2}</source>
        <translation>expected {0} columns ({1!r}-separated), got {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="361"/>
        <source>expected {0}, got &apos;{1}&apos;</source>
        <translation>expected {0}, got &apos;{1}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="362"/>
        <source>file is empty (expected a header line label,joint...,x,y,z)</source>
        <translation>file is empty (expected a header line label,joint...,x,y,z)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="363"/>
        <source>header: column &apos;{0}&apos; appears twice</source>
        <translation>header: column &apos;{0}&apos; appears twice</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="364"/>
        <source>header: columns x, y, z not found (expected label,joint...,x,y,z)</source>
        <translation>header: columns x, y, z not found (expected label,joint...,x,y,z)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="365"/>
        <source>header: expected {0} joint columns (one per axis), got {1} ({2})</source>
        <translation>header: expected {0} joint columns (one per axis), got {1} ({2})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="366"/>
        <source>header: joint column &apos;{0}&apos; appears twice</source>
        <translation>header: joint column &apos;{0}&apos; appears twice</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="367"/>
        <source>header: the first column must be &apos;label&apos; (expected label,joint...,x,y,z)</source>
        <translation>header: the first column must be &apos;label&apos; (expected label,joint...,x,y,z)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="368"/>
        <source>header: unknown column &apos;{0}&apos; after x, y, z (allowed: {1})</source>
        <translation>header: unknown column &apos;{0}&apos; after x, y, z (allowed: {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="369"/>
        <source>is a folder, not a point file</source>
        <translation>is a folder, not a point file</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="370"/>
        <source>missing value</source>
        <translation>missing value</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="371"/>
        <location filename="../../calib_gui/core_notes.py" line="390"/>
        <source>no such file</source>
        <translation>no such file</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="372"/>
        <source>no touches after the header</source>
        <translation>no touches after the header</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="373"/>
        <source>unit &apos;{0}&apos; contradicts the header&apos;s &apos;{1}&apos;</source>
        <translation>unit &apos;{0}&apos; contradicts the header&apos;s &apos;{1}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="374"/>
        <source>unknown angle unit &apos;{0}&apos; (use {1})</source>
        <translation>unknown angle unit &apos;{0}&apos; (use {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="375"/>
        <source>unknown length unit &apos;{0}&apos; (use {1})</source>
        <translation>unknown length unit &apos;{0}&apos; (use {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="378"/>
        <source>UTF-16 text (byte order mark at the start): save the session as UTF-8</source>
        <translation>UTF-16 text (byte order mark at the start): save the session as UTF-8</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="379"/>
        <source>a FIFO</source>
        <translation>a FIFO</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="380"/>
        <source>a device</source>
        <translation>a device</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="381"/>
        <source>a socket or other special file</source>
        <translation>a socket or other special file</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="382"/>
        <source>binary data, not text (NUL byte at byte {0}; UTF-16 text also has them): save the session as UTF-8 text</source>
        <translation>binary data, not text (NUL byte at byte {0}; UTF-16 text also has them): save the session as UTF-8 text</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="384"/>
        <source>document is larger than the limit of {0} ({1})</source>
        <translation>document is larger than the limit of {0} ({1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="385"/>
        <source>file is larger than the limit of {0}</source>
        <translation>file is larger than the limit of {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="386"/>
        <source>file is larger than the limit of {0} ({1})</source>
        <translation>file is larger than the limit of {0} ({1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="387"/>
        <source>is a folder, not a session file</source>
        <translation>is a folder, not a session file</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="388"/>
        <source>nested more than {0} levels deep in brackets ([ and {{), the limit</source>
        <translation>nested more than {0} levels deep in brackets ([ and {{), the limit</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="389"/>
        <source>nested more than {0} levels deep in indentation, the limit</source>
        <translation>nested more than {0} levels deep in indentation, the limit</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="391"/>
        <source>no such file: it is a link to &apos;{0}&apos;, which does not exist (share not mounted?)</source>
        <translation>no such file: it is a link to &apos;{0}&apos;, which does not exist (share not mounted?)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="392"/>
        <source>not UTF-8 text (byte {0})</source>
        <translation>not UTF-8 text (byte {0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="393"/>
        <source>not a regular file ({0}): read sessions from ordinary files</source>
        <translation>not a regular file ({0}): read sessions from ordinary files</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="396"/>
        <source>anchors and aliases (&amp;, *) are not allowed in session files</source>
        <translation>anchors and aliases (&amp;, *) are not allowed in session files</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="397"/>
        <source>file is empty (expected a BaseCal session)</source>
        <translation>file is empty (expected a BaseCal session)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="398"/>
        <source>file is empty (expected {0})</source>
        <translation>file is empty (expected {0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="399"/>
        <source>invalid YAML: nested too deeply</source>
        <translation>invalid YAML: nested too deeply</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="400"/>
        <source>invalid YAML: {0}</source>
        <translation>invalid YAML: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="401"/>
        <source>no migration from version {0}</source>
        <translation>no migration from version {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="404"/>
        <source>duplicate key</source>
        <translation>duplicate key</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="405"/>
        <source>expected a list of {0}, got {1}</source>
        <translation>expected a list of {0}, got {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="406"/>
        <source>expected a list, got {0}</source>
        <translation>expected a list, got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="407"/>
        <source>expected a mapping (key: value), got {0}</source>
        <translation>expected a mapping (key: value), got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="408"/>
        <source>expected a number, got {0}</source>
        <translation>expected a number, got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="409"/>
        <source>expected a whole number &gt;= 1, got {0}</source>
        <translation>expected a whole number &gt;= 1, got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="410"/>
        <source>expected one of {0}, got &apos;{1}&apos;</source>
        <translation>expected one of {0}, got &apos;{1}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="411"/>
        <source>expected text, got {0}</source>
        <translation>expected text, got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="412"/>
        <source>expected true or false, got {0}</source>
        <translation>expected true or false, got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="413"/>
        <source>expected {0} {1}, got {2}</source>
        <translation>expected {0} {1}, got {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="414"/>
        <source>expected {0}, got {1}</source>
        <translation>expected {0}, got {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="415"/>
        <source>give exactly one of {0}, got {1}</source>
        <translation>give exactly one of {0}, got {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="416"/>
        <source>invalid text: lone surrogate \u{0:04x} (not a Unicode character)</source>
        <translation>invalid text: lone surrogate \u{0:04x} (not a Unicode character)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="417"/>
        <source>joint values</source>
        <translation>joint values</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="418"/>
        <source>keys must be plain names</source>
        <translation>keys must be plain names</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="419"/>
        <source>missing required key &apos;version&apos;</source>
        <translation>missing required key &apos;version&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="420"/>
        <source>missing required key &apos;{0}&apos;</source>
        <translation>missing required key &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="421"/>
        <source>must be a finite number, got {0}</source>
        <translation>must be a finite number, got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="422"/>
        <source>must be a positive number, got {0}</source>
        <translation>must be a positive number, got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="423"/>
        <source>must not be empty</source>
        <translation>must not be empty</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="424"/>
        <source>not a BaseCal session (expected &apos;format: {0}&apos;)</source>
        <translation>not a BaseCal session (expected &apos;format: {0}&apos;)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="425"/>
        <source>numbers</source>
        <translation>numbers</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="427"/>
        <source>unknown rotation convention &apos;{0}&apos; (use one of {1})</source>
        <translation>unknown rotation convention &apos;{0}&apos; (use one of {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="428"/>
        <source>unknown unit kind (units has length and angle)</source>
        <translation>unknown unit kind (units has length and angle)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="429"/>
        <source>value {0} must be a finite number, got {1}</source>
        <translation>value {0} must be a finite number, got {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="430"/>
        <source>version {0} was made by a newer BaseCal (this one reads up to {1}); please update BaseCal</source>
        <translation>version {0} was made by a newer BaseCal (this one reads up to {1}); please update BaseCal</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="433"/>
        <source>Tolerance {0}: must be a positive number, got {1:g}</source>
        <translation>Tolerance {0}: must be a positive number, got {1:g}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="434"/>
        <source>a pair needs two robots: add a robot first</source>
        <translation>a pair needs two robots: add a robot first</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="435"/>
        <source>a positioner has at most {0} axes</source>
        <translation>a positioner has at most {0} axes</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="436"/>
        <source>a positioner needs at least one axis</source>
        <translation>a positioner needs at least one axis</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="437"/>
        <location filename="../../calib_gui/core_notes.py" line="528"/>
        <source>axis</source>
        <translation>axis</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="438"/>
        <source>every robot is already paired with {0}</source>
        <translation>every robot is already paired with {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="439"/>
        <source>master and slave must be different robots</source>
        <translation>master and slave must be different robots</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="220"/>
        <location filename="../../calib_gui/core_notes.py" line="270"/>
        <location filename="../../calib_gui/core_notes.py" line="440"/>
        <source>positioner</source>
        <translation>positioner</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="441"/>
        <source>robot</source>
        <translation>robot</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="442"/>
        <source>robot &apos;{0}&apos; is used by {1}: change or remove that first</source>
        <translation>robot &apos;{0}&apos; is used by {1}: change or remove that first</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="443"/>
        <source>the {0} name must not be empty</source>
        <translation>the {0} name must not be empty</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="444"/>
        <source>there is already a {0} (or robot) named &apos;{1}&apos;</source>
        <translation>there is already a {0} (or robot) named &apos;{1}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="445"/>
        <source>unknown fit &apos;{0}&apos;</source>
        <translation>unknown fit &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="446"/>
        <source>unknown method &apos;{0}&apos;</source>
        <translation>unknown method &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="447"/>
        <source>unknown robot &apos;{0}&apos;</source>
        <translation>unknown robot &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="450"/>
        <source>a name must be one line of visible text, got {0!r}</source>
        <translation>a name must be one line of visible text, got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="451"/>
        <source>a positioner has 1 to {0} axes, got {1}</source>
        <translation>a positioner has 1 to {0} axes, got {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="452"/>
        <source>duplicate axis name &apos;{0}&apos;</source>
        <translation>duplicate axis name &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="453"/>
        <source>duplicate positioner &apos;{0}&apos; measured by &apos;{1}&apos;</source>
        <translation>duplicate positioner &apos;{0}&apos; measured by &apos;{1}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="454"/>
        <source>duplicate robot name &apos;{0}&apos;</source>
        <translation>duplicate robot name &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="455"/>
        <source>expected {0} joint values (one per axis), got {1}</source>
        <translation>expected {0} joint values (one per axis), got {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="456"/>
        <source>expected {0} joint values, got {1}</source>
        <translation>expected {0} joint values, got {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="457"/>
        <source>master and slave are the same robot &apos;{0}&apos;</source>
        <translation>master and slave are the same robot &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="458"/>
        <source>must be a positive number, got {0!r}</source>
        <translation>must be a positive number, got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="460"/>
        <source>positioner name &apos;{0}&apos; is also a robot name</source>
        <translation>positioner name &apos;{0}&apos; is also a robot name</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="461"/>
        <source>robot &apos;{0}&apos; is on two tracks</source>
        <translation>robot &apos;{0}&apos; is on two tracks</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="462"/>
        <source>robot &apos;{0}&apos; rides a track: make it the slave of the pair (track values are recorded for the slave)</source>
        <translation>robot &apos;{0}&apos; rides a track: make it the slave of the pair (track values are recorded for the slave)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="426"/>
        <location filename="../../calib_gui/core_notes.py" line="463"/>
        <source>unknown alignment method &apos;{0}&apos; (use laser or visual)</source>
        <translation>unknown alignment method &apos;{0}&apos; (use laser or visual)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="42"/>
        <source>axis &apos;{0}&apos;: a slip of {1} in the {2} of {3} (a tens or hundreds digit) is found but cannot be named: the rest fit as well without any one of them</source>
        <translation>axis &apos;{0}&apos;: a slip of {1} in the {2} of {3} (a tens or hundreds digit) is found but cannot be named: the rest fit as well without any one of them</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="464"/>
        <source>unknown angle unit &apos;{0}&apos; (use deg or rad)</source>
        <translation>unknown angle unit &apos;{0}&apos; (use deg or rad)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="465"/>
        <source>unknown axis type &apos;{0}&apos; (use rotary or linear)</source>
        <translation>unknown axis type &apos;{0}&apos; (use rotary or linear)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="466"/>
        <source>unknown fit &apos;{0}&apos; (use {1})</source>
        <translation>unknown fit &apos;{0}&apos; (use {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="467"/>
        <source>unknown length unit &apos;{0}&apos; (use mm or m)</source>
        <translation>unknown length unit &apos;{0}&apos; (use mm or m)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="468"/>
        <source>unknown method &apos;{0}&apos; (use {1})</source>
        <translation>unknown method &apos;{0}&apos; (use {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="469"/>
        <source>unknown robot &apos;{0}&apos; ({1}; robots are: {2})</source>
        <translation>unknown robot &apos;{0}&apos; ({1}; robots are: {2})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="472"/>
        <source>Broken pipe</source>
        <translation>Broken pipe</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="473"/>
        <source>Connection refused</source>
        <translation>Connection refused</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="474"/>
        <source>Connection reset by peer</source>
        <translation>Connection reset by peer</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="475"/>
        <source>Connection timed out</source>
        <translation>Connection timed out</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="476"/>
        <source>Device or resource busy</source>
        <translation>Device or resource busy</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="477"/>
        <source>File exists</source>
        <translation>File exists</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="478"/>
        <source>File name too long</source>
        <translation>File name too long</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="479"/>
        <source>Is a directory</source>
        <translation>Is a directory</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="480"/>
        <source>Network is unreachable</source>
        <translation>Network is unreachable</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="481"/>
        <source>No route to host</source>
        <translation>No route to host</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="482"/>
        <source>No space left on device</source>
        <translation>No space left on device</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="483"/>
        <source>No such file or directory</source>
        <translation>No such file or directory</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="484"/>
        <source>Not a directory</source>
        <translation>Not a directory</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="485"/>
        <source>Operation not permitted</source>
        <translation>Operation not permitted</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="486"/>
        <source>Permission denied</source>
        <translation>Permission denied</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="487"/>
        <source>Read-only file system</source>
        <translation>Read-only file system</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="488"/>
        <source>{0} or {1}</source>
        <translation>{0} or {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="489"/>
        <source>{0}, {1}</source>
        <translation>{0}, {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="155"/>
        <location filename="../../calib_gui/core_notes.py" line="490"/>
        <source>{0}; {1}</source>
        <translation>{0}; {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="493"/>
        <source>touch at {0} {1}</source>
        <translation>touch at {0} {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="494"/>
        <source>touch here</source>
        <translation>touch here</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="495"/>
        <source>touch {0} here</source>
        <translation>touch {0} here</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="498"/>
        <source>RWS connection lost ({0})</source>
        <translation>RWS connection lost ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="499"/>
        <source>RWS error {0}: {1}</source>
        <translation>RWS error {0}: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="500"/>
        <source>RWS refused the login (user/password?)</source>
        <translation>RWS refused the login (user/password?)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="501"/>
        <source>RWS: {0}</source>
        <translation>RWS: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="502"/>
        <source>expected an abb:// URL</source>
        <translation>expected an abb:// URL</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="503"/>
        <source>expected an ms-robtargets answer, got {0!r}</source>
        <translation>expected an ms-robtargets answer, got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="504"/>
        <source>external axes: expected 6 finite numbers, got {0}</source>
        <translation>external axes: expected 6 finite numbers, got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="505"/>
        <source>is Robot Web Services reachable (WAN port)?</source>
        <translation>is Robot Web Services reachable (WAN port)?</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="506"/>
        <source>malformed robtarget answer: {0}</source>
        <translation>malformed robtarget answer: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="507"/>
        <source>malformed robtarget: {0}</source>
        <translation>malformed robtarget: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="508"/>
        <source>option &apos;coordinate&apos;: use Base, World, Wobj or Tool, got {0!r}</source>
        <translation>option &apos;coordinate&apos;: use Base, World, Wobj or Tool, got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="509"/>
        <source>orientation: expected 4 finite numbers q1..q4, got {0}</source>
        <translation>orientation: expected 4 finite numbers q1..q4, got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="510"/>
        <source>orientation: quaternion norm is {0:.6f}, not 1</source>
        <translation>orientation: quaternion norm is {0:.6f}, not 1</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="511"/>
        <source>position: expected 3 finite numbers, got {0}</source>
        <translation>position: expected 3 finite numbers, got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="512"/>
        <source>robtarget answer lacks &apos;{0}&apos;</source>
        <translation>robtarget answer lacks &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="515"/>
        <location filename="../../calib_gui/core_notes.py" line="626"/>
        <source>internal error: {0}</source>
        <translation>internal error: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="516"/>
        <source>no answer for {0:g} s (controller hung?)</source>
        <translation>no answer for {0:g} s (controller hung?)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="517"/>
        <source>no reading within {0:g} s (state {1})</source>
        <translation>no reading within {0:g} s (state {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="518"/>
        <location filename="../../calib_gui/core_notes.py" line="587"/>
        <source>robot URL must not be empty</source>
        <translation>robot URL must not be empty</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="521"/>
        <source>the {0} client library is not installed ({1}); install it with: pip install &apos;basecal[{2}]&apos;</source>
        <translation>the {0} client library is not installed ({1}); install it with: pip install &apos;basecal[{2}]&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="524"/>
        <source>KUKAVARPROXY closed the connection</source>
        <translation>KUKAVARPROXY closed the connection</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="525"/>
        <source>KUKAVARPROXY closed the connection at once</source>
        <translation>KUKAVARPROXY closed the connection at once</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="526"/>
        <source>KUKAVARPROXY connection lost ({0})</source>
        <translation>KUKAVARPROXY connection lost ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="527"/>
        <source>KUKAVARPROXY did not confirm reading {0} (unknown variable or answer to another request)</source>
        <translation>KUKAVARPROXY did not confirm reading {0} (unknown variable or answer to another request)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="529"/>
        <source>cannot decode the KUKAVARPROXY answer ({0})</source>
        <translation>cannot decode the KUKAVARPROXY answer ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="530"/>
        <source>cannot read field {0!r} (expected NAME number)</source>
        <translation>cannot read field {0!r} (expected NAME number)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="531"/>
        <source>expected a KRL structure in braces, got {0!r}</source>
        <translation>expected a KRL structure in braces, got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="532"/>
        <source>expected a kuka:// URL</source>
        <translation>expected a kuka:// URL</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="533"/>
        <source>field {0} appears twice</source>
        <translation>field {0} appears twice</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="534"/>
        <source>is KUKAVARPROXY running on the controller, port 7000 open?</source>
        <translation>is KUKAVARPROXY running on the controller, port 7000 open?</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="535"/>
        <source>no {0} in the pose (fields: {1})</source>
        <translation>no {0} in the pose (fields: {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="537"/>
        <source>option &apos;var&apos;: not a KRL variable name: {0!r}</source>
        <translation>option &apos;var&apos;: not a KRL variable name: {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="538"/>
        <source>pose values must be finite</source>
        <translation>pose values must be finite</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="539"/>
        <source>the structure has no fields</source>
        <translation>the structure has no fields</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="540"/>
        <source>{0} is a joint value ({1}), not a pose; read $POS_ACT</source>
        <translation>{0} is a joint value ({1}), not a pose; read $POS_ACT</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="541"/>
        <source>{0}: {1}</source>
        <translation>{0}: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="544"/>
        <source>cannot connect to port {0} ({1})</source>
        <translation>cannot connect to port {0} ({1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="545"/>
        <location filename="../../calib_gui/core_notes.py" line="574"/>
        <source>connection refused on port {0}</source>
        <translation>connection refused on port {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="546"/>
        <source>no answer on port {0} (timed out; wrong address or firewall?)</source>
        <translation>no answer on port {0} (timed out; wrong address or firewall?)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="547"/>
        <source>unknown host name</source>
        <translation>unknown host name</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="551"/>
        <source>cell &apos;{0}&apos; already exists with {1}={2:g}</source>
        <translation>cell &apos;{0}&apos; already exists with {1}={2:g}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="552"/>
        <source>cell &apos;{0}&apos; has no feature &apos;{1}&apos; (features: {2})</source>
        <translation>cell &apos;{0}&apos; has no feature &apos;{1}&apos; (features: {2})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="553"/>
        <source>cell &apos;{0}&apos; has no robot &apos;{1}&apos; (robots: {2})</source>
        <translation>cell &apos;{0}&apos; has no robot &apos;{1}&apos; (robots: {2})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="554"/>
        <source>connection lost (simulated)</source>
        <translation>connection lost (simulated)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="555"/>
        <source>connection refused (simulated)</source>
        <translation>connection refused (simulated)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="556"/>
        <source>expected 2 finite joint values (tilt, turn), got {0}</source>
        <translation>expected 2 finite joint values (tilt, turn), got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="557"/>
        <source>expected a sim:// URL</source>
        <translation>expected a sim:// URL</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="558"/>
        <source>option &apos;robot&apos;: cell &apos;{0}&apos; has robots {1}, not {2!r}</source>
        <translation>option &apos;robot&apos;: cell &apos;{0}&apos; has robots {1}, not {2!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="559"/>
        <source>option &apos;seed&apos;: must be a whole number</source>
        <translation>option &apos;seed&apos;: must be a whole number</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="560"/>
        <source>option &apos;tol&apos;: must be &gt; 0</source>
        <translation>option &apos;tol&apos;: must be &gt; 0</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="561"/>
        <source>unknown fault {0!r} (use {1})</source>
        <translation>unknown fault {0!r} (use {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="564"/>
        <source>external axis {0} is not in use on this controller</source>
        <translation>external axis {0} is not in use on this controller</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="565"/>
        <source>no external axis &apos;{0}&apos; (the controller reports {1})</source>
        <translation>no external axis &apos;{0}&apos; (the controller reports {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="566"/>
        <source>the controller reports no external axes, so there is no &apos;{0}&apos;</source>
        <translation>the controller reports no external axes, so there is no &apos;{0}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="567"/>
        <source>the controller reports no external axes, so there is no &apos;{0}&apos; (a UR arm has no external axes: type the positioner joints)</source>
        <translation>the controller reports no external axes, so there is no &apos;{0}&apos; (a UR arm has no external axes: type the positioner joints)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="570"/>
        <source>RTDE connection lost</source>
        <translation>RTDE connection lost</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="571"/>
        <source>RTDE read failed ({0})</source>
        <translation>RTDE read failed ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="572"/>
        <source>actual_TCP_pose: {0}</source>
        <translation>actual_TCP_pose: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="573"/>
        <source>cannot connect to RTDE port {0} ({1})</source>
        <translation>cannot connect to RTDE port {0} ({1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="575"/>
        <source>expected 6 finite numbers [x,y,z,rx,ry,rz], got {0}</source>
        <translation>expected 6 finite numbers [x,y,z,rx,ry,rz], got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="576"/>
        <source>expected a ur:// URL</source>
        <translation>expected a ur:// URL</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="577"/>
        <source>is the controller on and RTDE reachable?</source>
        <translation>is the controller on and RTDE reachable?</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="578"/>
        <source>ur-rtde always connects to port {0}; remove &apos;:{1}&apos;</source>
        <translation>ur-rtde always connects to port {0}; remove &apos;:{1}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="581"/>
        <source>host name {0!r}: expected one word of visible characters</source>
        <translation>host name {0!r}: expected one word of visible characters</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="582"/>
        <source>missing host name</source>
        <translation>missing host name</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="583"/>
        <source>option &apos;{0}&apos;: expected a number, got {1!r}</source>
        <translation>option &apos;{0}&apos;: expected a number, got {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="584"/>
        <source>option &apos;{0}&apos;: expected at most {1} visible characters, got {2!r}</source>
        <translation>option &apos;{0}&apos;: expected at most {1} visible characters, got {2!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="585"/>
        <source>option &apos;{0}&apos;: must be &gt;= {1:g}, got {2}</source>
        <translation>option &apos;{0}&apos;: must be &gt;= {1:g}, got {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="586"/>
        <source>port must be a number 0-65535</source>
        <translation>port must be a number 0-65535</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="588"/>
        <source>unknown controller scheme &apos;{0}&apos; (use {1})</source>
        <translation>unknown controller scheme &apos;{0}&apos; (use {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="589"/>
        <source>unknown option &apos;{0}&apos; (allowed: {1})</source>
        <translation>unknown option &apos;{0}&apos; (allowed: {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="592"/>
        <source>HSES 0x75 instance {0}: expected 52 data bytes, got {1}</source>
        <translation>HSES 0x75 instance {0}: expected 52 data bytes, got {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="593"/>
        <source>HSES 0x75 instance {0}: {1}</source>
        <translation>HSES 0x75 instance {0}: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="594"/>
        <source>answer has {0} data bytes, its header says {1}</source>
        <translation>answer has {0} data bytes, its header says {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="595"/>
        <source>answer of {0} bytes is shorter than the 32-byte header</source>
        <translation>answer of {0} bytes is shorter than the 32-byte header</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="596"/>
        <source>answer to request {0}, expected {1}</source>
        <translation>answer to request {0}, expected {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="597"/>
        <source>answer to service 0x{0:02x}, expected 0x{1:02x}</source>
        <translation>answer to service 0x{0:02x}, expected 0x{1:02x}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="598"/>
        <source>cannot reach UDP port {0} ({1})</source>
        <translation>cannot reach UDP port {0} ({1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="599"/>
        <source>controller error: status 0x{0:02x}, added status 0x{1:04x}</source>
        <translation>controller error: status 0x{0:02x}, added status 0x{1:04x}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="600"/>
        <source>expected a yaskawa:// URL</source>
        <translation>expected a yaskawa:// URL</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="601"/>
        <source>expected at least 6 axis values, got {0}</source>
        <translation>expected at least 6 axis values, got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="602"/>
        <source>no HSES server on UDP port {0} (is the High-Speed Ethernet Server function enabled?)</source>
        <translation>no HSES server on UDP port {0} (is the High-Speed Ethernet Server function enabled?)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="603"/>
        <source>not a robot-control answer (ACK {0}, division {1})</source>
        <translation>not a robot-control answer (ACK {0}, division {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="604"/>
        <source>not an HSES answer (starts with {0!r})</source>
        <translation>not an HSES answer (starts with {0!r})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="605"/>
        <source>option &apos;ppu&apos; (pulses per deg or mm of each station axis) is required with &apos;station&apos;</source>
        <translation>option &apos;ppu&apos; (pulses per deg or mm of each station axis) is required with &apos;station&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="606"/>
        <source>option &apos;ppu&apos;: 1 to 8 positive numbers</source>
        <translation>option &apos;ppu&apos;: 1 to 8 positive numbers</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="607"/>
        <source>option &apos;ppu&apos;: expected numbers separated by commas, got {0!r}</source>
        <translation>option &apos;ppu&apos;: expected numbers separated by commas, got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="608"/>
        <source>option &apos;{0}&apos;: expected {1}..{2}, got {3!r}</source>
        <translation>option &apos;{0}&apos;: expected {1}..{2}, got {3!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="609"/>
        <source>robot R{0}: data type {1}, expected 16 (base coordinates)</source>
        <translation>robot R{0}: data type {1}, expected 16 (base coordinates)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="610"/>
        <source>station S{0}: data type {1}, expected 0 (pulses)</source>
        <translation>station S{0}: data type {1}, expected 0 (pulses)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="613"/>
        <source>sensor URL must not be empty</source>
        <translation>sensor URL must not be empty</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="616"/>
        <source>cannot open ({0})</source>
        <translation>cannot open ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="617"/>
        <source>no reply for {0:g} s (board hung?)</source>
        <translation>no reply for {0:g} s (board hung?)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="618"/>
        <source>no such port</source>
        <translation>no such port</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="619"/>
        <source>no valid line for {0:g} s: received {1} bytes that are not the LaserBuzz protocol, ending {2!r} (wrong baud rate or another device?)</source>
        <translation>no valid line for {0:g} s: received {1} bytes that are not the LaserBuzz protocol, ending {2!r} (wrong baud rate or another device?)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="620"/>
        <source>permission denied (add yourself to the dialout group)</source>
        <translation>permission denied (add yourself to the dialout group)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="621"/>
        <source>port busy (another program has it open?)</source>
        <translation>port busy (another program has it open?)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="624"/>
        <source>dead_after ({0}) must be &gt;= stale_after ({1})</source>
        <translation>dead_after ({0}) must be &gt;= stale_after ({1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="625"/>
        <source>device lost (unplugged?)</source>
        <translation>device lost (unplugged?)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="627"/>
        <source>no HELLO within {0:g} s - wrong device or baud rate?</source>
        <translation>no HELLO within {0:g} s - wrong device or baud rate?</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="628"/>
        <source>unsupported LaserBuzz protocol version {0} (this program speaks {1})</source>
        <translation>unsupported LaserBuzz protocol version {0} (this program speaks {1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="629"/>
        <source>{0} must be &gt; 0, got {1!r}</source>
        <translation>{0} must be &gt; 0, got {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="632"/>
        <source>ERR needs a numeric code, got {0!r}</source>
        <translation>ERR needs a numeric code, got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="633"/>
        <source>LEVEL must be 0-100, got {0}</source>
        <translation>LEVEL must be 0-100, got {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="634"/>
        <source>LEVEL needs an integer, got {0!r}</source>
        <translation>LEVEL needs an integer, got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="635"/>
        <source>bad protocol version {0!r} in {1!r}</source>
        <translation>bad protocol version {0!r} in {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="636"/>
        <source>empty line</source>
        <translation>empty line</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="637"/>
        <source>expected 0 or 1, got {0!r} in {1!r}</source>
        <translation>expected 0 or 1, got {0!r} in {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="638"/>
        <source>line is {0} bytes, at most {1} allowed</source>
        <translation>line is {0} bytes, at most {1} allowed</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="639"/>
        <source>line must not contain a line break: {0!r}</source>
        <translation>line must not contain a line break: {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="640"/>
        <source>not a LaserBuzz greeting: {0!r}</source>
        <translation>not a LaserBuzz greeting: {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="641"/>
        <source>unknown command {0!r}</source>
        <translation>unknown command {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="642"/>
        <source>unknown message {0!r}</source>
        <translation>unknown message {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="643"/>
        <source>{0} needs an argument 0 or 1</source>
        <translation>{0} needs an argument 0 or 1</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="644"/>
        <source>{0} needs one argument 0 or 1, got {1!r}</source>
        <translation>{0} needs one argument 0 or 1, got {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="645"/>
        <source>{0} takes no argument, got {1!r}</source>
        <translation>{0} takes no argument, got {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="648"/>
        <source>expected a sim:// URL, got {0!r}</source>
        <translation>expected a sim:// URL, got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="649"/>
        <source>sim option &apos;beam&apos;: expected 0 or 1, got {0!r}</source>
        <translation>sim option &apos;beam&apos;: expected 0 or 1, got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="650"/>
        <source>sim option &apos;capture&apos;: must be &gt; 0 mm (the offset from which no light arrives), got {0!r}</source>
        <translation>sim option &apos;capture&apos;: must be &gt; 0 mm (the offset from which no light arrives), got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="651"/>
        <source>sim option &apos;fault&apos;: expected one of {0}, got {1!r}</source>
        <translation>sim option &apos;fault&apos;: expected one of {0}, got {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="652"/>
        <source>sim option &apos;fw&apos;: expected 1-32 letters, digits or . _ + -, got {0!r}</source>
        <translation>sim option &apos;fw&apos;: expected 1-32 letters, digits or . _ + -, got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="653"/>
        <source>sim option &apos;tol&apos;: must be &gt; 0</source>
        <translation>sim option &apos;tol&apos;: must be &gt; 0</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="654"/>
        <source>sim option {0!r}: expected 3 finite numbers within +-{1:g} mm, got {2!r}</source>
        <translation>sim option {0!r}: expected 3 finite numbers within +-{1:g} mm, got {2!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="655"/>
        <source>sim option {0!r}: expected 3 numbers, got {1!r}</source>
        <translation>sim option {0!r}: expected 3 numbers, got {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="656"/>
        <source>sim option {0!r}: expected a finite number, got {1!r}</source>
        <translation>sim option {0!r}: expected a finite number, got {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="657"/>
        <source>sim option {0!r}: expected a number, got {1!r}</source>
        <translation>sim option {0!r}: expected a number, got {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="658"/>
        <source>sim option {0!r}: expected x,y,z, got {1!r}</source>
        <translation>sim option {0!r}: expected x,y,z, got {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="659"/>
        <source>sim option {0!r}: must be &gt;= {1:g}, got {2!r}</source>
        <translation>sim option {0!r}: must be &gt;= {1:g}, got {2!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="660"/>
        <source>sim option {0!r}: the hole axis direction must not be zero, got {1!r}</source>
        <translation>sim option {0!r}: the hole axis direction must not be zero, got {1!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="661"/>
        <source>unknown sim option {0!r}</source>
        <translation>unknown sim option {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="664"/>
        <source>hole axis direction must not be zero</source>
        <translation>hole axis direction must not be zero</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="667"/>
        <source>capture range must be &gt; 0 mm, got {0!r}</source>
        <translation>capture range must be &gt; 0 mm, got {0!r}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="670"/>
        <source>no uncertainty for the circle fit: {0}</source>
        <translation>no uncertainty for the circle fit: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_rows.py" line="94"/>
        <source>axis &apos;{0}&apos; radius must be a number, got &apos;{1}&apos;</source>
        <translation>axis &apos;{0}&apos; radius must be a number, got &apos;{1}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_rows.py" line="111"/>
        <source>{0}: size must be a number, got &apos;{1}&apos;</source>
        <translation>{0}: size must be a number, got &apos;{1}&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_rows.py" line="192"/>
        <source>current touches</source>
        <translation>current touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/dialogs/plan_rows.py" line="192"/>
        <source>the session&apos;s touches</source>
        <translation>the session&apos;s touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/exporting.py" line="87"/>
        <source>{0}.

The record is in {1}, without controller files. Export again with the controller files (their headers say FAIL)?</source>
        <extracomment>Size of the 3-D picture put into the exported report (OpenGL view only).</extracomment>
        <translation>{0}.

The record is in {1}, without controller files. Export again with the controller files (their headers say FAIL)?</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/exporting.py" line="89"/>
        <source>Calibration marked FAIL</source>
        <translation>Calibration marked FAIL</translation>
    </message>
    <message>
        <location filename="../../calib_gui/window/exporting.py" line="97"/>
        <source>Exported {0} files to {1}, controller files marked FAIL</source>
        <translation>Exported {0} files to {1}, controller files marked FAIL</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="119"/>
        <location filename="../../calib_gui/session/document.py" line="110"/>
        <source>track of {0}</source>
        <translation>track of {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/document.py" line="115"/>
        <source>pair {0}-{1}</source>
        <translation>pair {0}-{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="116"/>
        <source>The file&apos;s value is bad ({0}): type a new one (the file is unchanged until you save)</source>
        <translation>The file&apos;s value is bad ({0}): type a new one (the file is unchanged until you save)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="119"/>
        <source>Missing: type a number in {0} (this touch is left out until then)</source>
        <translation>Missing: type a number in {0} (this touch is left out until then)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="120"/>
        <source>Missing: type a number (this touch is left out until then)</source>
        <translation>Missing: type a number (this touch is left out until then)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="129"/>
        <source>Not used: this touch is disabled</source>
        <translation>Not used: this touch is disabled</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="131"/>
        <source>Not used: {0}</source>
        <translation>Not used: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="131"/>
        <source>its calibration is not solved</source>
        <translation>its calibration is not solved</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="136"/>
        <source>Residual {0:.3f} {1} = {2:.1f} sigma (touch sigma {3:g} {1}, {4})</source>
        <translation>Residual {0:.3f} {1} = {2:.1f} sigma (touch sigma {3:g} {1}, {4})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="139"/>
        <source>Unusually large (&gt; {0:g} sigma): re-check this touch or untick &apos;enabled&apos;</source>
        <translation>Unusually large (&gt; {0:g} sigma): re-check this touch or untick &apos;enabled&apos;</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="142"/>
        <source>Laser-confirmed at {0}</source>
        <translation>Laser-confirmed at {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="147"/>
        <source>not testable (the fit follows this touch exactly)</source>
        <translation>not testable (the fit follows this touch exactly)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="148"/>
        <source>{0:.1f} sigma (normalised)</source>
        <translation>{0:.1f} sigma (normalised)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="149"/>
        <source> (approximate: equal leverage assumed)</source>
        <translation> (approximate: equal leverage assumed)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="151"/>
        <source>{0} Outlier: {1}{2}</source>
        <translation>{0} Outlier: {1}{2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="153"/>
        <source> once the outliers are left out</source>
        <translation> once the outliers are left out</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="154"/>
        <source>{0} Suspect: {1:.1f} sigma (normalised){2}{3}</source>
        <translation>{0} Suspect: {1:.1f} sigma (normalised){2}{3}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="155"/>
        <source>(not flagged as an outlier: about 1 touch in 370 is this far by chance)</source>
        <translation>(not flagged as an outlier: about 1 touch in 370 is this far by chance)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="157"/>
        <source>Normalised residual {0:.1f} sigma with the outliers in the fit, {1:.1f} sigma without them: not an outlier itself{2}</source>
        <translation>Normalised residual {0:.1f} sigma with the outliers in the fit, {1:.1f} sigma without them: not an outlier itself{2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="160"/>
        <source>Normalised residual {0}{1}</source>
        <translation>Normalised residual {0}{1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="162"/>
        <source>Leaving it out: the fit cannot be solved ({0})</source>
        <translation>Leaving it out: the fit cannot be solved ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="164"/>
        <source>Leaving it out: its influence on the result is not measured ({0})</source>
        <translation>Leaving it out: its influence on the result is not measured ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="166"/>
        <source>Leaving it out {0}</source>
        <translation>Leaving it out {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="169"/>
        <source>Without it the fit is consistent (p {0:.2g})</source>
        <translation>Without it the fit is consistent (p {0:.2g})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="170"/>
        <source>Without it the fit is still inconsistent (p {0:.2g})</source>
        <translation>Without it the fit is still inconsistent (p {0:.2g})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="171"/>
        <source>Residual {0:.3f} {1} (touch sigma {2:.3g} {1}, {3})</source>
        <translation>Residual {0:.3f} {1} (touch sigma {2:.3g} {1}, {3})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="174"/>
        <source>Left out of the fit: the results are those of the other touches</source>
        <translation>Left out of the fit: the results are those of the other touches</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="176"/>
        <source>Re-check this touch</source>
        <translation>Re-check this touch</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="178"/>
        <source>Re-check this touch, or untick &apos;enabled&apos; to leave it out</source>
        <translation>Re-check this touch, or untick &apos;enabled&apos; to leave it out</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="200"/>
        <source>Read from the robot controller (Record touch); a value typed over a read one counts as typed</source>
        <translation>Read from the robot controller (Record touch); a value typed over a read one counts as typed</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="203"/>
        <source>Read from the robot controller: {0}; typed: {1}</source>
        <translation>Read from the robot controller: {0}; typed: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="196"/>
        <source>{0}: {1:.1f} sigma (normalised); see its residual</source>
        <translation>{0}: {1:.1f} sigma (normalised); see its residual</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/appearance.py" line="198"/>
        <source>Unusually large residual; see its residual</source>
        <translation>Unusually large residual; see its residual</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="71"/>
        <source>&apos;{0}&apos; is not yes/no (use 1/0, true/false, yes/no)</source>
        <extracomment>Without diagnostics, a residual larger than this many touch sigmas is highlighted as unusually large. Marks in the residual cell (never colour alone). ``data(index, SOURCE_ROLE)``: ``&quot;controller&quot;`` (recorded from the robot), ``&quot;typed&quot;`` or the fields read (``&quot;controller: master&quot;``: :func:`core.model.provenance.source_text`); the mark beside its row number.</extracomment>
        <translation>&apos;{0}&apos; is not yes/no (use 1/0, true/false, yes/no)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="78"/>
        <source>&apos;{0}&apos; is not an alignment (use laser or visual; &apos;l&apos; or &apos;v&apos; is enough)</source>
        <translation>&apos;{0}&apos; is not an alignment (use laser or visual; &apos;l&apos; or &apos;v&apos; is enough)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="106"/>
        <source>Type a number: decimal comma and − are accepted; Delete clears</source>
        <extracomment>Header tooltips by column kind.</extracomment>
        <translation>Type a number: decimal comma and − are accepted; Delete clears</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="107"/>
        <source>A name for the touch (free text)</source>
        <translation>A name for the touch (free text)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="108"/>
        <source>laser (confirmed by the sensor) or visual; type l or v</source>
        <translation>laser (confirmed by the sensor) or visual; type l or v</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="109"/>
        <source>Untick to leave the touch out of the fit (Space toggles)</source>
        <translation>Untick to leave the touch out of the fit (Space toggles)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/cells.py" line="110"/>
        <source>Distance between the touch and the fitted model</source>
        <translation>Distance between the touch and the fitted model</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/point_tables.py" line="149"/>
        <source> (in {0})</source>
        <extracomment>The roles :meth:`PointTableModel.data` answers (as ints: a paint asks thousands of times). A cell&apos;s flags by (editable, a check box).</extracomment>
        <translation> (in {0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/core_notes.py" line="335"/>
        <location filename="../../calib_gui/models/paste.py" line="128"/>
        <source>line {0}: {1}</source>
        <translation>line {0}: {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="98"/>
        <source>{0} from {1}</source>
        <translation>{0} from {1}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="130"/>
        <source>line {0}: &apos;{1}&apos; is not a pose like the first line</source>
        <translation>line {0}: &apos;{1}&apos; is not a pose like the first line</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="143"/>
        <location filename="../../calib_gui/models/paste.py" line="171"/>
        <location filename="../../calib_gui/models/paste.py" line="179"/>
        <source>Paste refused, nothing was changed: {0}</source>
        <translation>Paste refused, nothing was changed: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="158"/>
        <source>{0} columns pasted, but only {1} fit from &apos;{2}&apos; ({3})</source>
        <translation>{0} columns pasted, but only {1} fit from &apos;{2}&apos; ({3})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="166"/>
        <source>row {0}, {1}: {2}</source>
        <translation>row {0}, {1}: {2}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="170"/>
        <source> (and {0} more)</source>
        <translation> (and {0} more)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="183"/>
        <source>Pasted X Y Z of {0} poses</source>
        <translation>Pasted X Y Z of {0} poses</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="183"/>
        <source>Pasted X Y Z of 1 pose</source>
        <translation>Pasted X Y Z of 1 pose</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="200"/>
        <source>Paste {0} rows</source>
        <translation>Paste {0} rows</translation>
    </message>
    <message>
        <location filename="../../calib_gui/models/paste.py" line="200"/>
        <source>Paste 1 row</source>
        <translation>Paste 1 row</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/scheduler.py" line="154"/>
        <source>diagnostics failed: {0}</source>
        <extracomment>Three solves in a row slower than this (ms) move later solves off the GUI thread. Diagnostics are computed this long (ms) after the last new result (one per pause in typing). Sessions with more touches than this are solved on a worker thread from the start. Leave-one-out variant of the live diagnostics (see :func:`core.analysis.diagnostics.diagnose`).</extracomment>
        <translation>diagnostics failed: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/report_pdf.py" line="99"/>
        <source>{0}: Qt wrote no PDF (is the folder writable?)</source>
        <translation>{0}: Qt wrote no PDF (is the folder writable?)</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="48"/>
        <source>no error</source>
        <extracomment>Delay between the last edit and the recovery copy (ms). Sessions with more touches than this are written on a worker thread. Why a recovery slot&apos;s lock file could not be taken (``QLockFile.error()``), for the message.</extracomment>
        <translation>no error</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="49"/>
        <source>another BaseCal window holds it</source>
        <translation>another BaseCal window holds it</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="50"/>
        <source>no permission to create the lock file</source>
        <translation>no permission to create the lock file</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="51"/>
        <source>unknown error</source>
        <translation>unknown error</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="76"/>
        <source>{0}: cannot open for writing ({1})</source>
        <extracomment>Permissions of the recovery folder and of the files in it.</extracomment>
        <translation>{0}: cannot open for writing ({1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="81"/>
        <location filename="../../calib_gui/session/autosave.py" line="84"/>
        <source>{0}: cannot write ({1})</source>
        <translation>{0}: cannot write ({1})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="107"/>
        <source>{0}: cannot lock recovery slot {1} ({2})</source>
        <translation>{0}: cannot lock recovery slot {1} ({2})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/autosave.py" line="322"/>
        <source>Recovery copy could not be written: {0}</source>
        <translation>Recovery copy could not be written: {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/point_advice.py" line="65"/>
        <source>A new row for that point: jog both robots to it and type what their pendants read</source>
        <translation>A new row for that point: jog both robots to it and type what their pendants read</translation>
    </message>
    <message>
        <location filename="../../calib_gui/panels/verdict.py" line="59"/>
        <source>Add a point near ({0})</source>
        <translation>Add a point near ({0})</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/alignment.py" line="114"/>
        <source>Laser aligned - F9 records {0}</source>
        <translation>Laser aligned - F9 records {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/alignment.py" line="114"/>
        <source>the selected row</source>
        <translation>the selected row</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/alignment.py" line="118"/>
        <source>Laser aligned - select a touch row to record it</source>
        <translation>Laser aligned - select a touch row to record it</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/alignment.py" line="123"/>
        <source>Laser-confirm {0}</source>
        <translation>Laser-confirm {0}</translation>
    </message>
    <message>
        <location filename="../../calib_gui/session/alignment.py" line="124"/>
        <source>{0}: laser alignment recorded at {1}</source>
        <translation>{0}: laser alignment recorded at {1}</translation>
    </message>
</context>
</TS>
