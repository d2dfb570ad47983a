"""C++ names derived from DBC names (one place, so the header and the docs agree)."""
from __future__ import annotations

import re

# Units that carry no dimension: no suffix on the field name.
_DIMENSIONLESS = {"", "-", "1", "counts", "count"}


def camel(dbc_name: str) -> str:
    """EMERGENCY_STOP -> EmergencyStop; WheelOdometry stays WheelOdometry."""
    if dbc_name.isupper() or "_" in dbc_name:
        return "".join(part.capitalize() for part in dbc_name.split("_") if part)
    return dbc_name[:1].upper() + dbc_name[1:]


def snake(name: str) -> str:
    """VelocitySetpoint -> velocity_setpoint; WHEEL_L -> wheel_l."""
    s = re.sub(r"([a-z0-9])([A-Z])", r"\1_\2", name)
    s = re.sub(r"([A-Z]+)([A-Z][a-z])", r"\1_\2", s)
    return s.lower()


def unit_suffix(unit: str) -> str:
    """rad/s -> rad_s; "" -> "" (SI unit in the field name, as the style asks)."""
    if unit.strip() in _DIMENSIONLESS:
        return ""
    return re.sub(r"[^A-Za-z0-9]+", "_", unit.strip().replace("%", "pct")).strip("_")


def field_name(signal_name: str, unit: str) -> str:
    base = snake(signal_name)
    suffix = unit_suffix(unit)
    return f"{base}_{suffix}" if suffix and not base.endswith("_" + suffix) else base


def constant(value_name: str) -> str:
    """RUNNING -> kRunning; HOST_FAULT -> kHostFault; WHEEL_L -> kWheelL."""
    return "k" + "".join(part.capitalize() for part in value_name.split("_") if part)


def is_identifier(text: str) -> bool:
    return re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", text) is not None
