"""The Robot dock's choice of controller: driver, address, external axes and track axis, remembered per driver in QSettings.

Keys: ``robot/driver`` (the scheme last used), ``robot/address/<scheme>``,
``robot/axes/<scheme>`` and ``robot/track/<scheme>`` (what was typed for that driver).
"""
from __future__ import annotations

from PySide6.QtCore import QSettings, Slot
from PySide6.QtWidgets import QComboBox, QFormLayout, QLineEdit, QWidget

from ..tr import QT_TR_NOOP, tr
from .device_dock import narrow_combo

__all__ = ["DRIVERS", "RobotForm", "robot_url"]

#: (label, scheme, default address, default external axes giving the positioner joints); labels are shown
#: through tr() (product and protocol names stay as they are in every language)
DRIVERS: list[tuple[str, str, str, str]] = [
    (QT_TR_NOOP("Simulated cell (training)"), "sim", "cell?robot=A", "E1, E2"),
    ("Universal Robots (RTDE)", "ur", "192.168.0.10", ""),
    ("ABB IRC5 (Robot Web Services)", "abb", "192.168.125.1", "eax_a, eax_b"),
    ("KUKA KR C4 (KUKAVARPROXY)", "kuka", "10.0.0.5", "E1, E2"),
    ("Yaskawa (High-Speed Ethernet Server)", "yaskawa", "192.168.255.1?station=1&ppu=1000,1000", "S1, S2"),
]


def robot_url(scheme: str, address: str) -> str:
    """The connection URL: ``address`` as it is when it has a scheme, else ``scheme://address``."""
    address = address.strip()
    return address if "://" in address else f"{scheme}://{address}"


class RobotForm(QFormLayout):
    """Driver combo (``driver_combo``), address (``address_edit``), external axes (``axes_edit``) and the track's
    external axis (``track_edit``)."""

    def __init__(self, body: QWidget, settings: QSettings | None = None) -> None:
        super().__init__()
        self._settings = settings
        self.setRowWrapPolicy(QFormLayout.RowWrapPolicy.WrapLongRows)  # labels above the fields in a narrow dock
        self.driver_combo = narrow_combo(QComboBox(body))
        self.driver_combo.setObjectName("robotDriver")
        for label, scheme, _, _ in DRIVERS:
            self.driver_combo.addItem(tr(label), scheme)
        self.driver_combo.activated.connect(self._driver_chosen)
        self.addRow(tr("&Driver"), self.driver_combo)
        self.address_edit = QLineEdit(body)
        self.address_edit.setObjectName("robotAddress")
        self.address_edit.setToolTip(tr("Host name or IP address (options after '?', see docs/robot-connections.md), "
                                        "or a full URL such as kuka://10.0.0.5:7000"))
        self.addRow(tr("&Address"), self.address_edit)
        self.axes_edit = QLineEdit(body)
        self.axes_edit.setObjectName("robotAxes")
        self.axes_edit.setToolTip(tr("The controller's external axes giving the positioner's joints, in axis order "
                                     "(e.g. E1, E2); empty: type the joint values"))
        self.addRow(tr("&External axes"), self.axes_edit)
        self.track_edit = QLineEdit(body)
        self.track_edit.setObjectName("robotTrackAxis")
        self.track_edit.setToolTip(tr("The controller's external axis giving the track position of a robot on a track "
                                      "(e.g. E1 on a KUKA KL track, eax_a on an ABB IRBT); empty: type the track values"))
        self.addRow(tr("Track axis"), self.track_edit)
        self._restore()

    @property
    def scheme(self) -> str:
        return str(self.driver_combo.currentData())

    def current_url(self) -> str:
        return robot_url(self.scheme, self.address_edit.text())

    def axes_map(self) -> list[str]:
        """The external axes giving the positioner joints, in axis order."""
        return [a.strip() for a in self.axes_edit.text().replace(";", ",").split(",") if a.strip()]

    def track_axis(self) -> str:
        """The external axis giving the track position ("": none, the track values are typed)."""
        return self.track_edit.text().strip()

    def set_enabled(self, on: bool) -> None:
        """Let the driver and address be changed (not while connected)."""
        for w in (self.driver_combo, self.address_edit):
            w.setEnabled(on)

    def _restore(self) -> None:
        s = self._settings
        scheme = str(s.value("robot/driver", "sim")) if s is not None else "sim"
        index = max(self.driver_combo.findData(scheme), 0)
        self.driver_combo.setCurrentIndex(index)
        self._driver_chosen(index)

    def remember(self) -> None:
        """Store the driver and what was typed for it."""
        if self._settings is None:
            return
        scheme = self.scheme
        self._settings.setValue("robot/driver", scheme)
        self._settings.setValue(f"robot/address/{scheme}", self.address_edit.text().strip())
        self._settings.setValue(f"robot/axes/{scheme}", self.axes_edit.text().strip())
        self._settings.setValue(f"robot/track/{scheme}", self.track_axis())

    @Slot(int)
    def _driver_chosen(self, index: int) -> None:
        _, scheme, address, axes = DRIVERS[index]
        if self._settings is not None:
            address = str(self._settings.value(f"robot/address/{scheme}", address))
            axes = str(self._settings.value(f"robot/axes/{scheme}", axes))
        self.address_edit.setText(address)
        self.axes_edit.setText(axes)
        self.track_edit.setText(str(self._settings.value(f"robot/track/{scheme}", "")) if self._settings is not None else "")

    def choose_driver(self, scheme: str, address: str | None = None) -> None:
        """Select the driver ``scheme`` (``ur``, ``abb``, ``kuka``, ``yaskawa``, ``sim``) and optionally an address."""
        index = self.driver_combo.findData(scheme)
        if index < 0:
            raise ValueError(f"unknown driver {scheme!r} (use {', '.join(d[1] for d in DRIVERS)})")
        self.driver_combo.setCurrentIndex(index)
        self._driver_chosen(index)
        if address is not None:
            self.address_edit.setText(address)
