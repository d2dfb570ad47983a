"""Codec units: one per message, or one per family of per-node messages.

A unit is what becomes one C++ struct with one encode() and one decode().
The C++ type of each field is chosen here (one place for the rule):
  * VAL_ table + CoopnavEnum  -> that enum class;
  * factor 1, integral offset -> the smallest integer type holding [min|max]
                                 (CoopnavFlags signals too; their bits get constants);
  * otherwise                 -> float when every raw value converts to float and
                                 back exactly (|raw| <= 2^24), else double.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from .model import Database, Message, Signal
from .naming import camel, field_name

FLOAT_EXACT_RAW = 1 << 24


def int_type(low: int, high: int) -> str:
    for bits in (8, 16, 32, 64):
        if low >= 0 and high < (1 << bits):
            return f"std::uint{bits}_t"
        if low >= -(1 << (bits - 1)) and high < (1 << (bits - 1)):
            return f"std::int{bits}_t"
    raise ValueError(f"no integer type holds {low}..{high}")


def int_limits(cpp_type: str) -> tuple[int, int]:
    bits = int(re.search(r"\d+", cpp_type).group())
    if cpp_type.startswith("std::uint"):
        return 0, (1 << bits) - 1
    return -(1 << (bits - 1)), (1 << (bits - 1)) - 1


@dataclass
class Field:
    sig: Signal
    name: str
    kind: str       # "enum", "int", "float", "double"
    cpp_type: str   # the struct member's type
    raw_type: str   # enums: their underlying type

    @property
    def is_scaled(self) -> bool:
        return self.kind in ("float", "double")

    @property
    def offset_int(self) -> int:
        return int(self.sig.offset)


@dataclass
class Unit:
    name: str
    members: list[Message]
    fields: list[Field]

    @property
    def is_family(self) -> bool:
        return bool(self.members[0].family)

    @property
    def first(self) -> Message:
        return self.members[0]


def make_field(sig: Signal) -> Field:
    name = field_name(sig.name, sig.unit)
    integral = sig.factor == 1 and float(sig.offset).is_integer()
    if sig.enum_type:
        return Field(sig, name, "enum", sig.enum_type, int_type(sig.raw_min, sig.raw_max))
    if integral:
        low, high = sig.raw_min + int(sig.offset), sig.raw_max + int(sig.offset)
        cpp = int_type(low, high)
        return Field(sig, name, "int", cpp, cpp)
    exact = max(abs(sig.raw_min), abs(sig.raw_max)) <= FLOAT_EXACT_RAW
    return Field(sig, name, "float" if exact else "double", "float" if exact else "double", "")


def make_units(db: Database) -> list[Unit]:
    units: list[Unit] = []
    by_family: dict[str, Unit] = {}
    for msg in sorted(db.messages, key=lambda m: m.frame_id):
        if msg.family and msg.family in by_family:
            by_family[msg.family].members.append(msg)
            continue
        unit = Unit(msg.family or camel(msg.name), [msg], [make_field(s) for s in msg.signals])
        if msg.family:
            by_family[msg.family] = unit
        units.append(unit)
    return units


def node_of(msg: Message) -> int:
    """The node nibble of a family member's id (id = function << 4 | node)."""
    return msg.frame_id & 0xF
