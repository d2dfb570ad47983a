// Helpers shared by the protocol codec tests: set and read any codec field from a
// raw value, and an independent bit reader (written from the DBC definition of
// little-endian signals, not from the generated code) to check what encode() put
// on the wire. Test code only: uses the heap freely.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

#include "coopnav/protocol.hpp"

namespace coopnav::proto::test {

// Physical value of a raw value as the DBC defines it.
inline double physical_of(const SignalInfo& sig, std::int64_t raw) {
  return static_cast<double>(raw) * sig.factor + sig.offset;
}

// Sets a codec field to the physical value of `raw`.
template <typename T>
void set_from_raw(const SignalInfo& sig, T& field, std::int64_t raw) {
  if constexpr (std::is_enum_v<T>) {
    field = static_cast<T>(static_cast<std::underlying_type_t<T>>(raw));
  } else if constexpr (std::is_integral_v<T>) {
    field = static_cast<T>(std::llround(physical_of(sig, raw)));
  } else {
    field = static_cast<T>(physical_of(sig, raw));
  }
}

template <typename T>
double as_double(const T& field) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<double>(static_cast<std::underlying_type_t<T>>(field));
  } else {
    return static_cast<double>(field);
  }
}

// True when the raw value is acceptable for this field (enums: a named value).
template <typename T>
bool raw_is_valid(const SignalInfo& sig, std::int64_t raw) {
  if (raw < sig.raw_min || raw > sig.raw_max) return false;
  if constexpr (std::is_enum_v<T>) {
    return is_valid(static_cast<T>(static_cast<std::underlying_type_t<T>>(raw)));
  } else {
    return true;
  }
}

// Reads bit after bit: bit k of the payload is bit (k % 8) of byte k / 8 (Intel order).
inline std::int64_t wire_raw(const CanFrame& frame, const SignalInfo& sig) {
  std::uint64_t raw = 0;
  for (unsigned i = 0; i < sig.length; ++i) {
    const unsigned bit = sig.start_bit + i;
    const unsigned byte_bit = (frame.data[bit / 8u] >> (bit % 8u)) & 1u;
    raw |= static_cast<std::uint64_t>(byte_bit) << i;
  }
  if (sig.is_signed && sig.length < 64 && ((raw >> (sig.length - 1u)) & 1u) != 0) {
    return static_cast<std::int64_t>(raw) - (std::int64_t{1} << sig.length);
  }
  return static_cast<std::int64_t>(raw);
}

// Writes `raw` into the signal's bits of `frame` (for building invalid frames).
inline void put_wire_raw(CanFrame& frame, const SignalInfo& sig, std::int64_t raw) {
  const auto bits = static_cast<std::uint64_t>(raw);
  for (unsigned i = 0; i < sig.length; ++i) {
    const unsigned bit = sig.start_bit + i;
    const auto mask = static_cast<std::uint8_t>(1u << (bit % 8u));
    if (((bits >> i) & 1u) != 0) {
      frame.data[bit / 8u] = static_cast<std::uint8_t>(frame.data[bit / 8u] | mask);
    } else {
      frame.data[bit / 8u] = static_cast<std::uint8_t>(frame.data[bit / 8u] & ~mask);
    }
  }
}

// Smallest and largest raw value a field accepts (enums: named values only).
template <typename T>
std::int64_t lowest_valid_raw(const SignalInfo& sig) {
  std::int64_t raw = sig.raw_min;
  while (!raw_is_valid<T>(sig, raw)) ++raw;
  return raw;
}

template <typename T>
std::int64_t highest_valid_raw(const SignalInfo& sig) {
  std::int64_t raw = sig.raw_max;
  while (!raw_is_valid<T>(sig, raw)) --raw;
  return raw;
}

// The valid raw value nearest to physical zero.
template <typename T>
std::int64_t zero_raw(const SignalInfo& sig) {
  const double ideal = -sig.offset / sig.factor;
  auto raw = static_cast<std::int64_t>(std::llround(ideal));
  if (raw < sig.raw_min) raw = sig.raw_min;
  if (raw > sig.raw_max) raw = sig.raw_max;
  for (std::int64_t step = 0; step <= sig.raw_max - sig.raw_min; ++step) {
    if (raw_is_valid<T>(sig, raw + step)) return raw + step;
    if (raw_is_valid<T>(sig, raw - step)) return raw - step;
  }
  return lowest_valid_raw<T>(sig);
}

// Calls f.template operator()<Msg>() for every codec struct.
template <typename F, typename... Ts>
void for_each_type(TypeList<Ts...> /*types*/, F&& f) {
  (f.template operator()<Ts>(), ...);
}

// Node argument helpers: families take a node, single messages do not.
template <typename Msg>
constexpr bool is_family_v = requires {
  Msg::kIds;
};

template <typename Msg>
EncodeStatus encode_for(const Msg& msg, std::uint8_t node, CanFrame& frame) {
  if constexpr (is_family_v<Msg>) {
    return encode(msg, node, frame);
  } else {
    (void)node;
    return encode(msg, frame);
  }
}

template <typename Msg>
DecodeStatus decode_for(const CanFrame& frame, Msg& msg, std::uint8_t& node) {
  if constexpr (is_family_v<Msg>) {
    return decode(frame, msg, node);
  } else {
    node = kNoNode;
    return decode(frame, msg);
  }
}

// The ids and nodes a codec struct covers.
template <typename Msg>
std::size_t member_count() {
  if constexpr (is_family_v<Msg>) {
    return Msg::kMemberCount;
  } else {
    return 1;
  }
}

template <typename Msg>
std::uint32_t member_id(std::size_t i) {
  if constexpr (is_family_v<Msg>) {
    return Msg::kIds[i];
  } else {
    (void)i;
    return Msg::kId;
  }
}

template <typename Msg>
std::uint8_t member_node(std::size_t i) {
  if constexpr (is_family_v<Msg>) {
    return Msg::kNodes[i];
  } else {
    (void)i;
    return kNoNode;
  }
}

inline std::string describe(const char* message, const SignalInfo& sig, std::int64_t raw) {
  return std::string(message) + "." + sig.name + " raw " + std::to_string(raw);
}

}  // namespace coopnav::proto::test
