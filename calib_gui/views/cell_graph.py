"""The Cell tab's graph: robots and positioners as nodes, pairs and measurements as edges.

A thin view over :func:`core.present.cell_graph.cell_graph`: the widget draws what the
core computed (loop status, suspects, residuals) and never fits anything.
Status is shown with text and line style as well as colour (never colour
alone): a suspect edge is labelled "SUSPECT", edges of a loop that does not
close "in bad loop", unsolved ones "not solved" and dotted.

The world chooser (every robot of the session; one whose base is not known
is listed as "(base unknown)") emits :attr:`CellGraphWidget.worldChanged`;
the owner re-expresses the results (:func:`core.calibration.cell.reexpress`, no refit)
and calls :meth:`CellGraphWidget.set_results` again.
"""
from __future__ import annotations

import math

from PySide6.QtCore import QT_TR_NOOP, QLineF, QPointF, QRectF, QSize, Qt, Signal, Slot
from PySide6.QtGui import QBrush, QColor, QFont, QPainter, QPen
from PySide6.QtWidgets import QComboBox, QHBoxLayout, QLabel, QListWidget, QListWidgetItem, QSizePolicy, QVBoxLayout, QWidget

from calib_gui.tr import tr
from core.note import Note
from core.present.cell_graph import CellGraph, cell_graph

__all__ = ["CellGraphWidget", "GraphCanvas", "EDGE_LOOKS", "LOOP_LOOKS", "MAX_ASPECT"]

#: Edge status -> (colour, pen style, width, text shown after the label).
EDGE_LOOKS: dict[str, tuple[str, Qt.PenStyle, float, str]] = {
    "ok": ("#2e7d32", Qt.PenStyle.SolidLine, 2.0, ""),  # words marked for translation, shown with tr()
    "in_bad_loop": ("#ef6c00", Qt.PenStyle.DashLine, 2.5, QT_TR_NOOP("in bad loop")),
    "suspect": ("#c62828", Qt.PenStyle.SolidLine, 4.0, QT_TR_NOOP("SUSPECT")),
    "unsolved": ("#9e9e9e", Qt.PenStyle.DotLine, 1.5, QT_TR_NOOP("not solved")),
}
#: Loop consistency -> (symbol + word, colour).
LOOP_LOOKS = {True: ("\u2714 consistent", "#1b5e20"), False: ("\u2716 INCONSISTENT", "#b71c1c")}
#: The core's loop lines (core.present.cell_graph.LOOP_TEXTS), listed for the translation tools; a test checks them.
CORE_LOOP_TEXTS = (
    QT_TR_NOOP("{0}: consistent: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f})"),
    QT_TR_NOOP("{0}: consistent: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f}); "
               "suspect: {7}"),
    QT_TR_NOOP("{0}: INCONSISTENT: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f})"),
    QT_TR_NOOP("{0}: INCONSISTENT: {1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f}); "
               "suspect: {7}"),
)
#: Height (px) of the word beside a node ("world", "unknown base").
UNDER_H = 16.0
#: Half the height of a positioner's box (a robot's circle has radius NODE_R).
POSITIONER_HALF_H = 17.0
#: Largest ratio of the robots' ellipse's height to its width: a tall, narrow canvas (the Cell tab at
#: 1920x1080, ~445x700 px) draws the graph centred at this ratio rather than stretched to the canvas.
#: A wide canvas keeps its width: the edge labels are horizontal text and use it.
MAX_ASPECT = 1.3


def _crosses(line: QLineF, box: QRectF) -> bool:
    """Whether the segment ``line`` passes through the rectangle ``box``."""
    if box.contains(line.p1()) or box.contains(line.p2()):
        return True
    corners = (box.topLeft(), box.topRight(), box.bottomRight(), box.bottomLeft())
    bounded = QLineF.IntersectionType.BoundedIntersection
    return any(line.intersects(QLineF(corners[i], corners[(i + 1) % 4]))[0] == bounded for i in range(4))


class GraphCanvas(QWidget):
    """Paints a :class:`core.present.cell_graph.CellGraph` with QPainter (nodes on a circle)."""

    NODE_R = 26.0

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._graph: CellGraph | None = None
        #: Length unit of the residuals written on the edges (the session's).
        self.units = "mm"
        self.setMinimumSize(QSize(300, 240))
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Expanding)

    def set_graph(self, graph: CellGraph | None) -> None:
        self._graph = graph
        self.update()

    def graph(self) -> CellGraph | None:
        return self._graph

    def node_positions(self) -> dict[str, QPointF]:
        """Node centres in widget coordinates: robots on an ellipse, positioners on an inner one.

        Two robots go left and right on a canvas wider than tall (top and
        bottom otherwise), so their edge and a positioner between them get
        the canvas's long side.
        """
        g = self._graph
        if g is None:
            return {}
        w, h = self.width(), self.height()
        c = QPointF(w / 2, h / 2)
        # an ellipse that uses the canvas; the side margin (for edge labels) shrinks on a narrow one,
        # the top and bottom ones leave room for the word above or under a node
        Rx = max(w / 2 - self.NODE_R - min(60.0, 0.12 * w), 40.0)
        Ry = max(h / 2 - self.NODE_R - UNDER_H - 4, 40.0)
        R = min(Rx, Ry)
        Ry = min(Ry, MAX_ASPECT * Rx)  # tall and narrow: centred, not stretched
        robots = [n.name for n in g.nodes if n.kind == "robot"]
        others = [n.name for n in g.nodes if n.kind != "robot"]
        start = math.pi if len(robots) == 2 and w > h else -math.pi / 2
        pos: dict[str, QPointF] = {}
        for k, name in enumerate(robots):
            a = start + 2 * math.pi * k / max(len(robots), 1)
            pos[name] = QPointF(c.x() + Rx * math.cos(a), c.y() + Ry * math.sin(a))
        for k, name in enumerate(others):
            a = start + math.pi / max(len(robots), 1) + 2 * math.pi * k / max(len(others), 1)
            r = 0.0 if len(others) == 1 and len(robots) > 2 else 0.45 * R
            pos[name] = QPointF(c.x() + r * math.cos(a), c.y() + r * math.sin(a))
        return pos

    def node_under(self, node) -> str:
        """The word beside a node: 'world', 'unknown base' or ''."""
        return tr("world") if node.is_world else ("" if node.connected else tr("unknown base"))

    def node_rect(self, node, centre: QPointF) -> QRectF:
        """A node's outline: a robot's circle's square; a positioner's rounded box, as wide as its name and flatter."""
        r = self.NODE_R
        if node.kind == "robot":
            return QRectF(centre.x() - r, centre.y() - r, 2 * r, 2 * r)
        half_w = max(r, self.fontMetrics().horizontalAdvance(node.name) / 2 + 7)
        half_h = POSITIONER_HALF_H
        return QRectF(centre.x() - half_w, centre.y() - half_h, 2 * half_w, 2 * half_h)

    def under_rect(self, node, centre: QPointF) -> QRectF:
        """Where the word beside a node goes: above a node in the canvas's upper half (outside, away from the
        edges that leave it towards the centre), under it otherwise."""
        rect = self.node_rect(node, centre)
        width = max(90.0, self.fontMetrics().horizontalAdvance(self.node_under(node)) + 8)
        y = rect.top() - 2 - UNDER_H if centre.y() < self.height() / 2 - 1 else rect.bottom() + 2
        return QRectF(centre.x() - width / 2, y, width, UNDER_H)

    def node_boxes(self) -> dict[str, list[QRectF]]:
        """Node name -> what it covers: its outline and the box of the word beside it (if any)."""
        g, pos = self._graph, self.node_positions()
        out: dict[str, list[QRectF]] = {}
        for node in (g.nodes if g is not None else ()):
            c = pos[node.name]
            boxes = [self.node_rect(node, c)]
            if self.node_under(node):
                boxes.append(self.under_rect(node, c))
            out[node.name] = boxes
        return out

    def edge_texts(self) -> dict[tuple[str, int], str]:
        """(kind, session index) -> the text drawn next to that edge."""
        g = self._graph
        out: dict[tuple[str, int], str] = {}
        if g is None:
            return out
        for e in g.edges:
            extra = EDGE_LOOKS[e.status][3]
            # a positioner's edge is the robot that touched it: its number alone (the fit's residual RMS)
            text = e.label if e.kind == "pair" else ""
            if e.rms is not None and math.isfinite(e.rms):
                text += f" {e.rms:.2f} {self.units}"  # the residual RMS of the pair (or of the positioner fit)
            text = text.strip() or tr("measured")
            if extra:
                text += f" \u2013 {tr(extra)}"
            out[(e.kind, e.index)] = text
        return out

    def edge_segments(self) -> list[tuple[object, QPointF, QPointF]]:
        """(edge, start, end) of every drawn edge; parallel edges between the same nodes fan out."""
        g = self._graph
        if g is None:
            return []
        pos = self.node_positions()
        seen: dict[frozenset, int] = {}
        out = []
        for e in g.edges:
            if e.a not in pos or e.b not in pos:
                continue
            key = frozenset((e.a, e.b))
            k = seen.get(key, 0)
            seen[key] = k + 1
            a, b = pos[e.a], pos[e.b]
            off = k * 14.0
            dx, dy = b.x() - a.x(), b.y() - a.y()
            n = math.hypot(dx, dy) or 1.0
            nx, ny = -dy / n * off, dx / n * off
            out.append((e, QPointF(a.x() + nx, a.y() + ny), QPointF(b.x() + nx, b.y() + ny)))
        return out

    def label_boxes(self) -> dict[tuple[str, int], QRectF]:
        """(kind, session index) -> where that edge's text goes.

        Labels are placed shortest edge first (it has the fewest spots).  Each
        sits on its own edge at the first spot (centre first, then
        off-centre) that overlaps no node and no earlier label and crosses no
        other edge, so the text at a crossing (the diagonals of a four-robot
        cell) cannot be read as the other edge's; failing that, just beside its
        edge (either side) on such a spot; failing that, the spot that is
        least in the way (off the canvas is worst, then over a node or label,
        then across an edge, then within a few pixels of one).
        """
        texts = self.edge_texts()
        fm = self.fontMetrics()
        segments = self.edge_segments()
        taken = [box for boxes in self.node_boxes().values() for box in boxes]
        boxes: dict[tuple[str, int], QRectF] = {}
        # the shortest edges first: they have the fewest free spots (a positioner's edge to its robot)
        for e, a, b in sorted(segments, key=lambda s: QLineF(s[1], s[2]).length()):
            key = (e.kind, e.index)
            width = fm.horizontalAdvance(texts[key]) + 8
            others = [QLineF(a2, b2) for e2, a2, b2 in segments if e2 is not e]
            dx, dy = b.x() - a.x(), b.y() - a.y()
            n = math.hypot(dx, dy) or 1.0
            nx, ny = -dy / n, dx / n
            beside = 0.5 * (width * abs(nx) + 18 * abs(ny)) + 3  # box centre this far off the line: clear of it
            spots = [(t, 0.0) for t in (0.5, 0.38, 0.62, 0.28, 0.72, 0.2, 0.8)]
            spots += [(t, side * beside) for t in (0.5, 0.38, 0.62, 0.28, 0.72, 0.8) for side in (1, -1)]
            best, best_cost = None, math.inf
            for k, (t, off) in enumerate(spots):
                at = QPointF(a.x() + t * dx + off * nx, a.y() + t * dy + off * ny)
                box = QRectF(at.x() - width / 2, at.y() - 9, width, 18)
                margin = box.adjusted(-6, -3, 6, 3)  # not even touching another edge
                # worst first: off the canvas, over a node or label, across another edge, close to one;
                # then the order above
                cost = (10000 * (not self.rect().contains(box.toRect())) + 1000 * sum(box.intersects(o) for o in taken)
                        + sum(100 if _crosses(line, box) else 50 if _crosses(line, margin) else 0 for line in others) + k)
                if cost < best_cost:
                    best, best_cost = box, cost
                if cost < 50:  # clear of everything: take it
                    break
            boxes[key] = best
            taken.append(boxes[key])
        return boxes

    def paintEvent(self, event) -> None:  # noqa: N802 - Qt API
        p = QPainter(self)
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        p.fillRect(self.rect(), QColor("#ffffff"))
        g = self._graph
        if g is None or not g.nodes:
            p.setPen(QColor("#5f6368"))
            p.drawText(self.rect(), Qt.AlignmentFlag.AlignCenter, tr("No cell solved yet"))
            p.end()
            return
        pos = self.node_positions()
        texts = self.edge_texts()
        for e, a2, b2 in self.edge_segments():
            colour, style, width, _ = EDGE_LOOKS[e.status]
            p.setPen(QPen(QColor(colour), width, style if e.kind == "pair" or e.status != "ok" else Qt.PenStyle.DashDotLine))
            p.drawLine(a2, b2)
        # labels on a white box over the edges
        boxes = self.label_boxes()
        for e, _a, _b in self.edge_segments():
            key = (e.kind, e.index)
            box = boxes[key]
            p.setPen(Qt.PenStyle.NoPen)
            p.setBrush(QColor(255, 255, 255, 225))
            p.drawRect(box)
            p.setPen(QColor("#202124") if e.status == "ok" else QColor(EDGE_LOOKS[e.status][0]))
            p.drawText(box, Qt.AlignmentFlag.AlignCenter, texts[key])
        bold = QFont(self.font())
        bold.setBold(True)
        for node in g.nodes:
            c = pos[node.name]
            fill = QColor("#e8f0fe") if node.connected else QColor("#f1f3f4")
            p.setBrush(QBrush(fill))
            p.setPen(QPen(QColor("#1a73e8" if node.is_world else "#3c4043"), 3.0 if node.is_world else 1.5,
                          Qt.PenStyle.SolidLine if node.connected else Qt.PenStyle.DashLine))
            rect = self.node_rect(node, c)
            if node.kind == "robot":
                p.drawEllipse(rect)
            else:
                p.drawRoundedRect(rect, 6, 6)
            p.setFont(bold if node.is_world else self.font())
            p.setPen(QColor("#202124"))
            p.drawText(rect, Qt.AlignmentFlag.AlignCenter, node.name)
            under = self.node_under(node)
            if under:
                box = self.under_rect(node, c)
                p.setPen(Qt.PenStyle.NoPen)
                p.setBrush(QColor(255, 255, 255, 225))
                p.drawRect(box)
                p.setPen(QColor("#202124"))
                p.drawText(box, Qt.AlignmentFlag.AlignCenter, under)
            p.setFont(self.font())
        p.end()


class CellGraphWidget(QWidget):
    """The graph, a world chooser and the list of loop closures."""

    worldChanged = Signal(str)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._results = None
        self.canvas = GraphCanvas(self)
        self.world_box = QComboBox(self)
        self.world_box.setToolTip(tr("The robot whose base is the world; changing it re-expresses every frame (no refit).\n"
                                  "A robot whose base is not known yet can be chosen too: the cell is solved again."))
        self.world_box.currentIndexChanged.connect(self._on_world)
        self.loops = QListWidget(self)
        self.loops.setMaximumHeight(150)
        self.loops.setWordWrap(True)
        self.summary = QLabel(self)
        self.summary.setWordWrap(True)
        top = QHBoxLayout()
        world_label = QLabel(tr("&World:"), self)
        world_label.setBuddy(self.world_box)
        top.addWidget(world_label)
        top.addWidget(self.world_box)
        top.addStretch(1)
        lay = QVBoxLayout(self)
        lay.addLayout(top)
        lay.addWidget(self.canvas, 1)
        lay.addWidget(QLabel(tr("Loop closures:"), self))
        lay.addWidget(self.loops)
        lay.addWidget(self.summary)

    def results(self):
        return self._results

    def world(self) -> str:
        """The robot chosen as world ("" when there is none)."""
        return str(self.world_box.currentData() or "")

    def set_results(self, results) -> None:
        """Show ``results`` (a :class:`core.solve.Results`); ``None`` clears the view."""
        self._results = results
        if results is not None:
            self.canvas.units = results.session.units.length
        graph = cell_graph(results) if results is not None else None
        self.canvas.set_graph(graph)
        self.world_box.blockSignals(True)
        self.world_box.clear()
        if results is not None:
            for r in results.session.robots:  # every robot; the unplaced ones say so
                self.world_box.addItem(r if r in results.frames else tr("{0} (base unknown)").format(r), r)
            self.world_box.setCurrentIndex(self.world_box.findData(results.world))
        self.world_box.blockSignals(False)
        self.loops.clear()
        if graph is None:
            self.summary.setText("")
            return
        for lp in graph.loops:
            word, colour = LOOP_LOOKS[lp.consistent]
            text = lp.text.translated(tr) if isinstance(lp.text, Note) else lp.text
            item = QListWidgetItem(f"{word.split(' ')[0]} {text}")
            item.setForeground(QBrush(QColor(colour)))
            item.setToolTip(text)
            self.loops.addItem(item)
        if not graph.loops:
            self.loops.addItem(QListWidgetItem(tr("\u2013 no loop: the pairs form a tree (composed as in the paper)")))
        bad = sum(not lp.consistent for lp in graph.loops)
        unknown = [n.name for n in graph.nodes if not n.connected]
        text = tr("{0} loop(s), {1} inconsistent.").format(len(graph.loops), bad)
        if unknown:
            text += " " + tr("Unknown base: {0}.").format(", ".join(unknown))
        self.summary.setText(text)

    @Slot(int)
    def _on_world(self, index: int) -> None:
        name = str(self.world_box.itemData(index) or "")
        if name and self._results is not None and name != self._results.world:
            self.worldChanged.emit(name)
