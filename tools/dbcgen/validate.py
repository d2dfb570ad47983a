"""Whole-file checks of a parsed DBC against the coopnav rules, and derived data.

Raises DbcError (file:line: message) on the first problem. After validate()
every signal has raw_min/raw_max: the raw range encode and decode accept.
"""
from __future__ import annotations

import math

from .model import Database, DbcError, Message, Signal
from .naming import camel, constant, is_identifier

MAX_STANDARD_ID = 0x7FF
# CANopen keeps these free: NMT (0x000) and NMT error control / heartbeat (0x700-0x77F).
CANOPEN_RESERVED = ((0x000, 0x000), (0x700, 0x77F))
MAX_DLC = 8
# Messages of the bootloader protocol: the only ones allowed in the bootloader id range.
BOOTLOADER_PREFIX = "BOOT_"
_EPS = 1e-6


def _raw_bounds(sig: Signal) -> tuple[int, int]:
    if sig.is_signed:
        return -(1 << (sig.length - 1)), (1 << (sig.length - 1)) - 1
    return 0, (1 << sig.length) - 1


def _to_raw(physical: float, sig: Signal, rounding) -> int:
    q = (physical - sig.offset) / sig.factor
    nearest = round(q)
    if abs(q - nearest) <= _EPS * max(1.0, abs(q)):
        return int(nearest)
    return int(rounding(q))


def _check_signal(db: Database, msg: Message, sig: Signal) -> None:
    err = lambda text: DbcError(db.path, sig.line, f"{msg.name}.{sig.name}: {text}")  # noqa: E731
    if not sig.little_endian:
        raise err("big-endian (@0) signals are forbidden in coopnav; use @1 (little-endian)")
    if not 1 <= sig.length <= 64:
        raise err(f"length {sig.length} bits; a signal has 1 to 64 bits")
    if sig.start_bit + sig.length > msg.dlc * 8:
        raise err(f"bits {sig.start_bit}..{sig.start_bit + sig.length - 1} run past the DLC of "
                  f"{msg.dlc} bytes (last bit {msg.dlc * 8 - 1}); raise the DLC or move the signal")
    if not math.isfinite(sig.factor) or sig.factor <= 0:
        raise err(f"factor {sig.factor:g} must be positive")
    if sig.minimum > sig.maximum:
        raise err(f"minimum {sig.minimum:g} is above maximum {sig.maximum:g}")
    low, high = _raw_bounds(sig)
    if sig.minimum == 0 and sig.maximum == 0:
        sig.raw_min, sig.raw_max = low, high  # Vector's [0|0]: the whole raw range
    else:
        sig.raw_min = _to_raw(sig.minimum, sig, math.ceil)
        sig.raw_max = _to_raw(sig.maximum, sig, math.floor)
        if sig.raw_min < low or sig.raw_max > high:
            raise err(f"range [{sig.minimum:g}|{sig.maximum:g}] needs raw values {sig.raw_min}..{sig.raw_max}"
                      f", but {sig.length} {'signed' if sig.is_signed else 'unsigned'} bits hold "
                      f"{low}..{high}; widen the signal, raise the factor or narrow the range")
        if sig.raw_min > sig.raw_max:
            raise err("the range [min|max] holds no raw value at this factor")
    if sig.values:
        if not (sig.enum_type or sig.flags_type):
            raise DbcError(db.path, sig.values_line,
                           f'VAL_ table of {msg.name}.{sig.name} has no C++ type: add BA_ "CoopnavEnum" '
                           f'SG_ {msg.frame_id} {sig.name} "<EnumName>"; (or "CoopnavFlags" for bit names)')
        for raw, name in sig.values.items():
            if not is_identifier(name):
                raise DbcError(db.path, sig.values_line, f'VAL_ name "{name}" of {msg.name}.{sig.name} '
                               "must be an identifier (letters, digits, underscores)")
            if sig.enum_type and not sig.raw_min <= raw <= sig.raw_max:
                raise DbcError(db.path, sig.values_line, f"VAL_ value {raw} of {msg.name}.{sig.name} is "
                               f"outside the signal's range {sig.raw_min}..{sig.raw_max}")
            if sig.flags_type and (raw <= 0 or raw & (raw - 1) or raw >> sig.length):
                raise DbcError(db.path, sig.values_line, f"{msg.name}.{sig.name} is CoopnavFlags, so each VAL_"
                               f" value must be one bit of the {sig.length}-bit signal; {raw} is not")
    elif sig.enum_type or sig.flags_type:
        raise err("has a CoopnavEnum/CoopnavFlags attribute but no VAL_ table")
    if sig.enum_type and sig.flags_type:
        raise err("is both CoopnavEnum and CoopnavFlags; choose one")
    for type_name in (sig.enum_type, sig.flags_type):
        if type_name and not is_identifier(type_name):
            raise err(f'type name "{type_name}" must be a C++ identifier')
    if (sig.enum_type or sig.flags_type) and (sig.factor != 1 or sig.offset != 0):
        raise err("enum and flag signals must have factor 1 and offset 0")


def _check_overlaps(db: Database, msg: Message) -> None:
    owner: dict[int, Signal] = {}
    names: dict[str, Signal] = {}
    for sig in msg.signals:
        if sig.name in names:
            raise DbcError(db.path, sig.line, f"{msg.name} has two signals named {sig.name} "
                           f"(first on line {names[sig.name].line})")
        names[sig.name] = sig
        for bit in range(sig.start_bit, sig.start_bit + sig.length):
            if bit in owner:
                other = owner[bit]
                raise DbcError(db.path, sig.line, f"{msg.name}.{sig.name} (bits {sig.start_bit}.."
                               f"{sig.start_bit + sig.length - 1}) overlaps {other.name} (bits "
                               f"{other.start_bit}..{other.start_bit + other.length - 1}, line {other.line}) "
                               f"at bit {bit}")
            owner[bit] = sig


def _check_message(db: Database, msg: Message) -> None:
    err = lambda text: DbcError(db.path, msg.line, f"message {msg.name}: {text}")  # noqa: E731
    if msg.frame_id > MAX_STANDARD_ID:
        raise err(f"id {msg.frame_id} (0x{msg.frame_id:X}) is not an 11-bit standard id (max 0x7FF); "
                  "coopnav uses classic CAN with standard ids only")
    for low, high in CANOPEN_RESERVED:
        if low <= msg.frame_id <= high:
            span = f"0x{low:03X}" if low == high else f"range 0x{low:03X}-0x{high:03X}"
            raise err(f"id 0x{msg.frame_id:03X} is reserved by CANopen ({span}); "
                      "pick an id outside 0x000 and 0x700-0x77F")
    if not 0 <= msg.dlc <= MAX_DLC:
        raise err(f"DLC {msg.dlc}; classic CAN frames carry 0 to 8 bytes")
    if msg.transmitter not in db.nodes and msg.transmitter != "Vector__XXX":
        raise err(f"transmitter {msg.transmitter} is not listed in BU_")
    if not msg.signals:
        raise err("has no signals")
    for sig in msg.signals:
        _check_signal(db, msg, sig)
        for receiver in sig.receivers:
            if receiver not in db.nodes and receiver != "Vector__XXX":
                raise DbcError(db.path, sig.line, f"{msg.name}.{sig.name}: receiver {receiver} is not listed in BU_")
    _check_overlaps(db, msg)


def _check_families(db: Database) -> None:
    families: dict[str, list[Message]] = {}
    for msg in db.messages:
        if msg.family:
            if not is_identifier(msg.family):
                raise DbcError(db.path, msg.family_line, f'family name "{msg.family}" must be a C++ identifier')
            families.setdefault(msg.family, []).append(msg)
    struct_names = {camel(m.name): m for m in db.messages if not m.family}
    for name, members in families.items():
        first = members[0]
        if name in struct_names:
            raise DbcError(db.path, first.family_line, f"family {name} has the same C++ name as message "
                           f"{struct_names[name].name} (line {struct_names[name].line})")
        for msg in members[1:]:
            where = f"family {name}: {msg.name} differs from {first.name} (line {first.line})"
            if msg.dlc != first.dlc:
                raise DbcError(db.path, msg.line, f"{where}: DLC {msg.dlc} vs {first.dlc}")
            if msg.cycle_time_ms != first.cycle_time_ms:
                raise DbcError(db.path, msg.family_line, f"{where}: cycle time {msg.cycle_time_ms} ms "
                               f"vs {first.cycle_time_ms} ms")
            if msg.frame_id >> 4 != first.frame_id >> 4:
                raise DbcError(db.path, msg.line, f"{where}: id 0x{msg.frame_id:03X} has function 0x"
                               f"{msg.frame_id >> 4:02X}, not 0x{first.frame_id >> 4:02X} "
                               "(family members differ only in the node nibble)")
            if [s.name for s in msg.signals] != [s.name for s in first.signals]:
                raise DbcError(db.path, msg.line, f"{where}: signals {[s.name for s in msg.signals]} vs "
                               f"{[s.name for s in first.signals]}")
            for sig, ref in zip(msg.signals, first.signals):
                if sig.layout_key() != ref.layout_key():
                    raise DbcError(db.path, sig.line, f"{where}: signal {sig.name} is defined differently "
                                   f"(layout, scaling, range, unit or VAL_ table; compare line {ref.line})")


def _check_value_types(db: Database) -> None:
    seen: dict[str, tuple[Signal, Message]] = {}
    for msg in db.messages:
        for sig in msg.signals:
            type_name = sig.enum_type or sig.flags_type
            if not type_name:
                continue
            if type_name in seen:
                ref, ref_msg = seen[type_name]
                if (sig.values != ref.values or bool(sig.enum_type) != bool(ref.enum_type)
                        or sig.length != ref.length or sig.is_signed != ref.is_signed):
                    raise DbcError(db.path, sig.values_line, f"{msg.name}.{sig.name} uses type {type_name} with "
                                   f"a different VAL_ table or width than {ref_msg.name}.{ref.name} "
                                   f"(line {ref.values_line}); make them equal or use another type name")
            else:
                seen[type_name] = (sig, msg)
            names = [constant(n) for n in sig.values.values()]
            if len(set(names)) != len(names):
                raise DbcError(db.path, sig.values_line, f"VAL_ names of {msg.name}.{sig.name} collide as C++ names")


def bootloader_range(db: Database) -> tuple[int, int] | None:
    ids = db.bootloader_ids
    if not ids:
        return None
    return ids["CoopnavBootloaderIdMin"], ids["CoopnavBootloaderIdMax"]


def _check_bootloader_range(db: Database) -> None:
    if db.bootloader_ids and len(db.bootloader_ids) != 2:
        raise DbcError(db.path, db.bootloader_line, "set both CoopnavBootloaderIdMin and CoopnavBootloaderIdMax")
    span = bootloader_range(db)
    if span is None:
        return
    low, high = span
    if not 0 < low <= high <= MAX_STANDARD_ID:
        raise DbcError(db.path, db.bootloader_line, f"bootloader id range 0x{low:03X}-0x{high:03X} must be "
                       "a non-empty range of 11-bit ids above 0")
    for msg in db.messages:
        inside = low <= msg.frame_id <= high
        if inside and not msg.name.startswith(BOOTLOADER_PREFIX):
            raise DbcError(db.path, msg.line, f"message {msg.name}: id 0x{msg.frame_id:03X} is inside the range "
                           f"0x{low:03X}-0x{high:03X} reserved for the bootloader (CoopnavBootloaderIdMin/Max); "
                           f"only bootloader messages, named {BOOTLOADER_PREFIX}*, may use it")
        if not inside and msg.name.startswith(BOOTLOADER_PREFIX):
            raise DbcError(db.path, msg.line, f"message {msg.name}: a bootloader message ({BOOTLOADER_PREFIX}*) "
                           f"needs an id in the bootloader range 0x{low:03X}-0x{high:03X}, not 0x{msg.frame_id:03X}")


def validate(db: Database) -> Database:
    ids: dict[int, Message] = {}
    names: dict[str, Message] = {}
    for msg in db.messages:
        if msg.frame_id in ids:
            raise DbcError(db.path, msg.line, f"message {msg.name} reuses id {msg.frame_id} "
                           f"(0x{msg.frame_id:03X}) of {ids[msg.frame_id].name} (line {ids[msg.frame_id].line})")
        if msg.name in names:
            raise DbcError(db.path, msg.line, f"message name {msg.name} is used twice (line {names[msg.name].line})")
        ids[msg.frame_id], names[msg.name] = msg, msg
        _check_message(db, msg)
    _check_bootloader_range(db)
    if not db.messages:
        raise DbcError(db.path, 1, "no messages (BO_) in the file")
    _check_families(db)
    _check_value_types(db)
    for node, node_id in db.node_ids.items():
        if not 0 <= node_id <= 15:
            raise DbcError(db.path, db.node_id_lines.get(node, 1), f"node {node} has CoopnavNodeId {node_id}; node ids are 0..15 (one nibble)")
    return db
