"""The in-memory model of a DBC file, as the coopnav generator sees it.

Every object keeps the line it came from so that validation errors can say
`file:line: message`.
"""
from __future__ import annotations

from dataclasses import dataclass, field


class DbcError(Exception):
    """A problem in the DBC that a person has to fix; str() is `file:line: message`."""

    def __init__(self, path: str, line: int, message: str) -> None:
        super().__init__(f"{path}:{line}: {message}")
        self.path = path
        self.line = line
        self.message = message


@dataclass
class Signal:
    name: str
    start_bit: int
    length: int
    little_endian: bool
    is_signed: bool
    factor: float
    offset: float
    minimum: float
    maximum: float
    unit: str
    receivers: list[str]
    line: int
    # Filled from VAL_ / BA_ / CM_ statements.
    values: dict[int, str] = field(default_factory=dict)
    values_line: int = 0
    enum_type: str = ""   # BA_ "CoopnavEnum": the C++ enum class for the VAL_ table
    flags_type: str = ""  # BA_ "CoopnavFlags": the VAL_ table names single bits
    comment: str = ""
    # Raw range accepted by encode and decode (derived from [min|max]).
    raw_min: int = 0
    raw_max: int = 0

    def layout_key(self) -> tuple:
        """Everything that must be equal between members of a family."""
        return (self.name, self.start_bit, self.length, self.little_endian, self.is_signed,
                self.factor, self.offset, self.minimum, self.maximum, self.unit,
                tuple(sorted(self.values.items())), self.enum_type, self.flags_type)


@dataclass
class Message:
    frame_id: int
    name: str
    dlc: int
    transmitter: str
    line: int
    signals: list[Signal] = field(default_factory=list)
    comment: str = ""
    cycle_time_ms: int = 0
    family: str = ""
    family_line: int = 0

    def signal(self, name: str) -> Signal | None:
        for sig in self.signals:
            if sig.name == name:
                return sig
        return None


@dataclass
class AttributeDef:
    object_type: str  # "", "BU_", "BO_", "SG_", "EV_"
    name: str
    value_type: str   # INT, HEX, FLOAT, STRING, ENUM
    line: int
    default: str | None = None


@dataclass
class Database:
    path: str
    version: str = ""
    nodes: list[str] = field(default_factory=list)
    node_ids: dict[str, int] = field(default_factory=dict)
    node_id_lines: dict[str, int] = field(default_factory=dict)
    messages: list[Message] = field(default_factory=list)
    attribute_defs: dict[str, AttributeDef] = field(default_factory=dict)
    comment: str = ""
    # Global INT attributes CoopnavBootloaderIdMin/Max: ids kept free for the bootloader.
    bootloader_ids: dict[str, int] = field(default_factory=dict)
    bootloader_line: int = 0

    def message(self, frame_id: int) -> Message | None:
        for msg in self.messages:
            if msg.frame_id == frame_id:
                return msg
        return None
