"""Writes coopnav/protocol.hpp: the constexpr codec of every message."""
from __future__ import annotations

from .model import Database
from .naming import constant
from .validate import bootloader_range
from .units import Field, Unit, int_limits, make_units, node_of
from . import cpp_prelude


def _text(comment: str) -> str:
    """A DBC comment made safe for a // line."""
    return comment.replace("\n", " ").rstrip("\\").strip()


def _num(value: float) -> str:
    text = repr(float(value))
    return text if ("e" in text or "." in text or "inf" in text) else text + ".0"


def _i64(value: int) -> str:
    if value == -(1 << 63):
        return "(-9223372036854775807LL - 1)"
    return f"{value}LL"


def _mask(length: int) -> str:
    return f"0x{(1 << length) - 1:X}ull" if length < 64 else "0xFFFFFFFFFFFFFFFFull"


def _default(field: Field) -> str:
    sig = field.sig
    if field.kind == "enum":
        raw = 0 if 0 in sig.values else sorted(sig.values)[0]
        return f"{field.cpp_type}::{constant(sig.values[raw])}"
    low = sig.raw_min * sig.factor + sig.offset
    high = sig.raw_max * sig.factor + sig.offset
    value = 0.0 if low <= 0.0 <= high else (low if low > 0 else high)
    if field.kind == "int":
        return str(int(round(value)))
    return _num(value) + ("f" if field.kind == "float" else "")


def _describe(field: Field) -> str:
    sig = field.sig
    sign = "signed" if sig.is_signed else "unsigned"
    unit = f" {sig.unit}" if sig.unit else ""
    where = f"bits {sig.start_bit}..{sig.start_bit + sig.length - 1} {sign}"
    scale = f", LSB {sig.factor:g}{unit}" + (f", offset {sig.offset:g}" if sig.offset else "")
    text = f"{sig.name}: {where}{scale}, [{sig.minimum:g}|{sig.maximum:g}]"
    if sig.flags_type:
        text += f", bits in {sig.flags_type}"
    return text + (f". {_text(sig.comment)}" if sig.comment else "")


class _Writer:
    def __init__(self) -> None:
        self.lines: list[str] = []

    def __call__(self, line: str = "") -> None:
        self.lines.append(line)


def _emit_value_types(out: _Writer, units: list[Unit]) -> None:
    done: set[str] = set()
    for unit in units:
        for field in unit.fields:
            sig = field.sig
            type_name = sig.enum_type or sig.flags_type
            if not type_name or type_name in done:
                continue
            done.add(type_name)
            where = f"{unit.first.name}.{sig.name}"
            if sig.enum_type:
                out(f"// Values of {where} (VAL_ table){'.' if not sig.comment else ': ' + _text(sig.comment)}")
                out(f"enum class {type_name} : {field.raw_type} {{")
                for raw in sorted(sig.values):
                    out(f"  {constant(sig.values[raw])} = {raw},")
                out("};")
                out("")
                out(f"// True when `value` is one of the DBC's named values. O(1), real-time safe.")
                out(f"constexpr bool is_valid({type_name} value) noexcept {{")
                out("  switch (value) {")
                for raw in sorted(sig.values):
                    out(f"    case {type_name}::{constant(sig.values[raw])}:")
                out("      return true;")
                out("  }")
                out("  return false;")
                out("}")
                out("")
                out(f"// The DBC's name of `value` (\"RUNNING\"), or \"?\". Static storage, real-time safe.")
                out(f"constexpr const char* to_string({type_name} value) noexcept {{")
                out("  switch (value) {")
                for raw in sorted(sig.values):
                    out(f"    case {type_name}::{constant(sig.values[raw])}:")
                    out(f"      return \"{sig.values[raw]}\";")
                out("  }")
                out("  return \"?\";")
                out("}")
            else:
                out(f"// Bits of {where} (VAL_ table of single bits, CoopnavFlags).")
                out(f"struct {type_name} {{")
                all_bits = 0
                for raw in sorted(sig.values):
                    all_bits |= raw
                    out(f"  static constexpr {field.cpp_type} {constant(sig.values[raw])} = 0x{raw:X}u;  "
                        f"// bit {raw.bit_length() - 1}")
                out(f"  static constexpr {field.cpp_type} kAll = 0x{all_bits:X}u;  // every named bit")
                out("};")
            out("")


def _emit_struct(out: _Writer, unit: Unit) -> None:
    first = unit.first
    if unit.is_family:
        names = ", ".join(m.name for m in unit.members)
        out(f"// Family {unit.name}: one message per node with identical signals ({names}).")
    else:
        out(f"// {first.name}" + (f": {_text(first.comment)}" if first.comment else "."))
    for msg in unit.members if unit.is_family else []:
        if msg.comment:
            out(f"//   0x{msg.frame_id:03X} {msg.name}: {_text(msg.comment)}")
    out(f"struct {unit.name} {{")
    if unit.is_family:
        count = len(unit.members)
        out(f"  static constexpr std::size_t kMemberCount = {count};")
        out(f"  static constexpr std::uint32_t kIds[kMemberCount] = {{"
            + ", ".join(f"0x{m.frame_id:03X}u" for m in unit.members) + "};")
        out(f"  static constexpr std::uint8_t kNodes[kMemberCount] = {{"
            + ", ".join(str(node_of(m)) for m in unit.members) + "};")
        out(f"  static constexpr const char* kNames[kMemberCount] = {{"
            + ", ".join(f'"{m.name}"' for m in unit.members) + "};")
        out(f"  static constexpr const char* kName = \"{unit.name}\";")
    else:
        out(f"  static constexpr std::uint32_t kId = 0x{first.frame_id:03X}u;")
        out(f"  static constexpr const char* kName = \"{first.name}\";")
    out(f"  static constexpr std::uint8_t kDlc = {first.dlc};")
    out(f"  static constexpr std::uint16_t kCycleTimeMs = {first.cycle_time_ms};  // 0: sent on event")
    out(f"  static constexpr std::size_t kSignalCount = {len(unit.fields)};")
    out("  static constexpr SignalInfo kSignals[kSignalCount] = {")
    for field in unit.fields:
        sig = field.sig
        out(f"      {{\"{sig.name}\", \"{field.name}\", \"{sig.unit}\", {sig.start_bit}, {sig.length}, "
            f"{'true' if sig.is_signed else 'false'}, {_num(sig.factor)}, {_num(sig.offset)}, "
            f"{_num(sig.minimum)}, {_num(sig.maximum)}, {_i64(sig.raw_min)}, {_i64(sig.raw_max)}}},")
    out("  };")
    if unit.is_family:
        out("")
        out("  // The id of this family's message for `node`, or kNoId if the node has none. O(1).")
        out("  static constexpr std::uint32_t id_for_node(std::uint8_t node) noexcept {")
        out("    switch (node) {")
        for msg in unit.members:
            out(f"      case {node_of(msg)}:")
            out(f"        return 0x{msg.frame_id:03X}u;")
        out("      default:")
        out("        return kNoId;")
        out("    }")
        out("  }")
        out("  // The node whose message has `id`, or kNoNode if `id` is not in this family. O(1).")
        out("  static constexpr std::uint8_t node_from_id(std::uint32_t id) noexcept {")
        out("    switch (id) {")
        for msg in unit.members:
            out(f"      case 0x{msg.frame_id:03X}u:")
            out(f"        return {node_of(msg)};")
        out("      default:")
        out("        return kNoNode;")
        out("    }")
        out("  }")
    out("")
    for field in unit.fields:
        out(f"  // {_describe(field)}")
        out(f"  {field.cpp_type} {field.name} = {_default(field)};")
    out("};")
    out("")


def _emit_encode_field(out: _Writer, field: Field) -> None:
    sig = field.sig
    raw = f"raw_{field.name}"
    if field.kind == "enum":
        out(f"  if (!is_valid(msg.{field.name})) return EncodeStatus::kOutOfRange;")
        out(f"  const std::int64_t {raw} = static_cast<std::int64_t>(static_cast<{field.raw_type}>(msg.{field.name}));")
    elif field.kind == "int":
        type_low, type_high = int_limits(field.cpp_type)
        low, high = sig.raw_min + field.offset_int, sig.raw_max + field.offset_int
        checks = []
        if low > type_low:
            checks.append(f"msg.{field.name} < {low}")
        if high < type_high:
            checks.append(f"msg.{field.name} > {high}")
        if checks:
            out(f"  if ({' || '.join(checks)}) return EncodeStatus::kOutOfRange;")
        offset = f" - {_i64(field.offset_int)}" if field.offset_int else ""
        out(f"  const std::int64_t {raw} = static_cast<std::int64_t>(msg.{field.name}){offset};")
    else:
        out(f"  std::int64_t {raw} = 0;")
        out(f"  if (const EncodeStatus s = detail::physical_to_raw(static_cast<double>(msg.{field.name}), "
            f"{_num(sig.factor)}, {_num(sig.offset)}, {_i64(sig.raw_min)}, {_i64(sig.raw_max)}, {raw}); "
            "s != EncodeStatus::kOk) {")
        out("    return s;")
        out("  }")


def _emit_decode_field(out: _Writer, field: Field) -> None:
    sig = field.sig
    raw = f"raw_{field.name}"
    get = "detail::signed_field" if sig.is_signed else "detail::unsigned_field"
    out(f"  const std::int64_t {raw} = {get}(bits, {sig.start_bit}, {sig.length});")
    out(f"  if ({raw} < {_i64(sig.raw_min)} || {raw} > {_i64(sig.raw_max)}) return DecodeStatus::kOutOfRange;")
    if field.kind == "enum":
        out(f"  out.{field.name} = static_cast<{field.cpp_type}>(static_cast<{field.raw_type}>({raw}));")
        out(f"  if (!is_valid(out.{field.name})) return DecodeStatus::kOutOfRange;")
    elif field.kind == "int":
        offset = f" + {_i64(field.offset_int)}" if field.offset_int else ""
        out(f"  out.{field.name} = static_cast<{field.cpp_type}>({raw}{offset});")
    else:
        offset = f" + {_num(sig.offset)}" if sig.offset else ""
        value = f"static_cast<double>({raw}) * {_num(sig.factor)}{offset}"
        out(f"  out.{field.name} = " + (f"static_cast<float>({value});" if field.kind == "float" else f"{value};"))


def _emit_codec(out: _Writer, unit: Unit) -> None:
    name = unit.name
    node_arg = ", std::uint8_t node" if unit.is_family else ""
    out(f"// Encodes `msg` into `frame` (id, dlc, flags = 0, data; timestamp_ns untouched).")
    out("// Rejects, leaving `frame` unchanged: kNotFinite (NaN/inf), kOutOfRange (outside the DBC's")
    out("// [min|max] after rounding to the nearest LSB, or an unnamed enum value)"
        + (", kUnknownNode." if unit.is_family else "."))
    out("// O(signals), no allocation, no exceptions: real-time and ISR safe.")
    out(f"constexpr EncodeStatus encode(const {name}& msg{node_arg}, CanFrame& frame) noexcept {{")
    if unit.is_family:
        out(f"  const std::uint32_t id = {name}::id_for_node(node);")
        out("  if (id == kNoId) return EncodeStatus::kUnknownNode;")
    for field in unit.fields:
        _emit_encode_field(out, field)
    out("  std::uint64_t bits = 0;")
    for field in unit.fields:
        sig = field.sig
        out(f"  bits |= (static_cast<std::uint64_t>(raw_{field.name}) & {_mask(sig.length)}) << {sig.start_bit}u;")
    out(f"  frame.id = {'id' if unit.is_family else name + '::kId'};")
    out(f"  frame.dlc = {name}::kDlc;")
    out("  frame.flags = 0;")
    out("  detail::store_le(bits, frame);")
    out("  return EncodeStatus::kOk;")
    out("}")
    out("")
    node_out = ", std::uint8_t& node" if unit.is_family else ""
    out("// Decodes `frame` into `msg`" + (" and the sending/addressed `node`" if unit.is_family else "")
        + "; both are written only on kOk.")
    out("// Rejects: kNotDataFrame (RTR, error, extended or id > 0x7FF), kWrongId, kWrongDlc,")
    out("// kOutOfRange (a raw value outside the DBC's [min|max] or an unnamed enum value).")
    out("// O(signals), no allocation, no exceptions: real-time and ISR safe.")
    out(f"constexpr DecodeStatus decode(const CanFrame& frame, {name}& msg{node_out}) noexcept {{")
    out("  if (!detail::is_classic_data(frame)) return DecodeStatus::kNotDataFrame;")
    if unit.is_family:
        out(f"  const std::uint8_t from = {name}::node_from_id(frame.id);")
        out("  if (from == kNoNode) return DecodeStatus::kWrongId;")
    else:
        out(f"  if (frame.id != {name}::kId) return DecodeStatus::kWrongId;")
    out(f"  if (frame.dlc != {name}::kDlc) return DecodeStatus::kWrongDlc;")
    out("  const std::uint64_t bits = detail::load_le(frame);")
    out(f"  {name} out{{}};")
    for field in unit.fields:
        _emit_decode_field(out, field)
    out("  msg = out;")
    if unit.is_family:
        out("  node = from;")
    out("  return DecodeStatus::kOk;")
    out("}")
    out("")
    for const in ("", "const "):
        out(f"// Calls visit(const SignalInfo&, {const}field&) for each signal of {name}, in DBC order.")
        out(f"template <typename Visitor>")
        out(f"constexpr void visit_fields({const}{name}& msg, Visitor&& visit) {{")
        for index, field in enumerate(unit.fields):
            out(f"  visit({name}::kSignals[{index}], msg.{field.name});")
        out("}")
        out("")


def _emit_table(out: _Writer, db: Database, units: list[Unit]) -> None:
    rows = []
    for unit in units:
        for msg in unit.members:
            node = str(node_of(msg)) if unit.is_family else "kNoNode"
            family = unit.name if unit.is_family else ""
            rows.append((msg.frame_id, f"    {{0x{msg.frame_id:03X}u, {msg.dlc}, {msg.cycle_time_ms}, \"{msg.name}\", "
                         f"\"{family}\", {node}, {unit.name}::kSignals, {unit.name}::kSignalCount}},"))
    out(f"inline constexpr std::size_t kMessageCount = {len(rows)};")
    out("// Every message of the DBC, sorted by id (= by bus priority).")
    out("inline constexpr MessageInfo kMessages[kMessageCount] = {")
    for _, row in sorted(rows):
        out(row)
    out("};")
    out("")
    out("// The table entry of `id`, or nullptr. O(kMessageCount), no allocation, real-time safe.")
    out("constexpr const MessageInfo* find_message(std::uint32_t id) noexcept {")
    out("  for (const MessageInfo& info : kMessages) {")
    out("    if (info.id == id) return &info;")
    out("  }")
    out("  return nullptr;")
    out("}")
    out("")
    out("// Every codec struct, for compile-time iteration (tests, tools).")
    out("template <typename... Ts>")
    out("struct TypeList {};")
    out("using AllMessageTypes = TypeList<" + ", ".join(u.name for u in units) + ">;")
    out("")


def generate(db: Database, source_name: str) -> str:
    units = make_units(db)
    out = _Writer()
    out(cpp_prelude.banner(source_name, db, units))
    out(cpp_prelude.COMMON)
    for node, node_id in sorted(db.node_ids.items(), key=lambda kv: kv[1]):
        out(f"inline constexpr std::uint8_t {constant('NODE_' + node)} = {node_id};  // BU_ {node}")
    out("")
    span = bootloader_range(db)
    if span is not None:
        out("// Ids the bootloader owns (CoopnavBootloaderIdMin/Max); no application message uses them.")
        out(f"inline constexpr std::uint32_t kBootloaderIdMin = 0x{span[0]:03X}u;")
        out(f"inline constexpr std::uint32_t kBootloaderIdMax = 0x{span[1]:03X}u;")
        out("")
    _emit_value_types(out, units)
    for unit in units:
        _emit_struct(out, unit)
        _emit_codec(out, unit)
    _emit_table(out, db, units)
    out("}  // namespace coopnav::proto")
    return "\n".join(out.lines) + "\n"
