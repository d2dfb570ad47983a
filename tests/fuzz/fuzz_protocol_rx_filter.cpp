// Fuzz target: the host's CAN receive gate (host/can protocol_rx_filter) on
// arbitrary frame sequences, and the generated codec (protocols/coopnav.dbc)
// on every frame it lets through.
//
// Invariants:
//  - classify() agrees with the rule of protocol_rx_filter.hpp, written out
//    again here from the table (error > remote > extended > unknown id > DLC);
//  - the counters add up to the frames classified, accepted + rejected();
//  - an accepted frame is one of the table's ids with its DLC, and when the
//    codec decodes it the round trip holds (fuzz_support.hpp: values finite
//    and in the DBC range, same raw bits, within one LSB);
//  - receive_protocol_frame() returns exactly the accepted frames, in order,
//    then the port's own status (kTimeout / kInterfaceDown / kIoError);
//  - the loop gate's kernel_filters() pass every operating id and no other 11-bit id.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "coopnav/can/protocol_rx_filter.hpp"
#include "fuzz_support.hpp"
#include "scripted_can_port.hpp"

using namespace coopnav;
using coopnav::fuzz::Bytes;

namespace {

can::RxVerdict expected_verdict(const CanFrame& f) {
  if (f.is_error()) return can::RxVerdict::kErrorFrame;
  if (f.is_remote()) return can::RxVerdict::kRemoteFrame;
  if (f.is_extended()) return can::RxVerdict::kExtendedId;
  const proto::MessageInfo* info = proto::find_message(f.id);
  if (info == nullptr) return can::RxVerdict::kUnknownId;
  return f.dlc == info->dlc ? can::RxVerdict::kAccepted : can::RxVerdict::kWrongDlc;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const std::uint8_t ending = in.u8();
  std::vector<CanFrame> frames;
  while (!in.empty() && frames.size() < 512) frames.push_back(fuzz::frame_from(in));

  can::ProtocolRxFilter filter;
  FUZZ_CHECK(filter.is_valid(), "the generated table is not sorted by id");
  std::vector<CanFrame> accepted;
  for (const CanFrame& f : frames) {
    const can::RxVerdict v = filter.classify(f);
    FUZZ_CHECK(v == expected_verdict(f), fuzz::describe(f));
    if (v != can::RxVerdict::kAccepted) continue;
    accepted.push_back(f);
    const proto::MessageInfo* info = filter.find(f.id);
    FUZZ_CHECK(info != nullptr && info->id == f.id && info->dlc == f.dlc, fuzz::describe(f));
    fuzz::check_codec_round_trip(f);
  }
  const can::RxRejectCounters& c = filter.counters();
  FUZZ_CHECK(c.accepted == accepted.size(), "accepted count");
  FUZZ_CHECK(c.accepted + c.rejected() == frames.size(), "counters do not add up to the frames classified");

  // The receive loop on a port that delivers the same frames.
  fuzz::ScriptedCanPort port;
  port.incoming = frames;
  const CanStatus endings[] = {CanStatus::kTimeout, CanStatus::kInterfaceDown, CanStatus::kIoError};
  port.end_status = endings[ending % 3];
  can::ProtocolRxFilter gate;
  std::size_t got = 0;
  for (;;) {
    CanFrame out;
    const CanStatus s = can::receive_protocol_frame(port, gate, out, 0);
    if (s != CanStatus::kOk) {
      FUZZ_CHECK(s == port.end_status, "receive_protocol_frame returned another status than the port's");
      break;
    }
    FUZZ_CHECK(got < accepted.size(), "receive_protocol_frame returned more frames than were accepted");
    const CanFrame& want = accepted[got++];
    FUZZ_CHECK(out.id == want.id && out.dlc == want.dlc && out.flags == want.flags &&
                   std::equal(out.data, out.data + CanFrame::kMaxDlc, want.data),
               "receive_protocol_frame returned another frame: " + fuzz::describe(out));
  }
  FUZZ_CHECK(got == accepted.size(), "receive_protocol_frame lost accepted frames");
  FUZZ_CHECK(port.delivered == frames.size(), "receive_protocol_frame left frames in the port");

  // Kernel filters of the loop's gate (the operating messages): every one of
  // their ids passes, any other standard id does not.
  const can::ProtocolRxFilter operating(can::operating_messages());
  CanFilter filters[CanPort::kMaxFilters];
  const std::size_t n = operating.kernel_filters(filters, CanPort::kMaxFilters);
  FUZZ_CHECK(n == can::operating_messages().size(), "kernel_filters wrote " + std::to_string(n));
  for (const CanFrame& f : frames) {
    // An 11-bit frame (ids above 0x7FF cannot reach a port as standard frames).
    if (f.is_error() || f.is_extended() || f.is_remote() || f.id > CanFrame::kMaxStandardId) continue;
    bool passes = false;
    for (std::size_t i = 0; i < n; ++i) passes = passes || filters[i].matches(f);
    FUZZ_CHECK(passes == (operating.find(f.id) != nullptr), "kernel filters disagree: " + fuzz::describe(f));
  }
  return 0;
}
