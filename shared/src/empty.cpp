// Keeps coopnav_shared a real library while it is header-only.
namespace coopnav::detail {
void shared_library_anchor() noexcept {}
}  // namespace coopnav::detail
