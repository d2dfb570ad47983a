// V4l2Sink -> V4L2 loopback device -> V4l2Source / CaptureThread, on the two
// v4l2loopback devices of tools/vcan-vm --v4l2 (card labels coopnav-twin-0 and
// coopnav-twin-1; docs/twin.md): the path of the digital twin's frames into an
// unchanged `coopnav run`. A writer thread puts numbered 640x480 frames (a
// gradient, the frame counter and a stream number as black/white blocks in
// the top rows) on a device as YUYV; the reader on the same device must get
// them at 640x480, with their pixels within YUYV's losses, in order, none
// twice, and none once the writer stops (the capture thread's counters stand
// still). v4l2-ctl (v4l-utils), where installed, judges what the devices
// announce.
//
// Without the two devices (no v4l2loopback module: the VM's V4L2 part could
// not be built, or this kernel runs the test directly without the module) the
// test prints why and exits with kSkipExitCode, which CTest reports as
// skipped (SKIP_RETURN_CODE in tests/hil/v4l2.cmake). COOPNAV_V4L2_LOOP_DEVICES
// ("/dev/videoA,/dev/videoB") names other devices.
#include <CppUTest/TestHarness.h>

#include <dirent.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "child_process.hpp"
#include "coopnav/camera/capture_thread.hpp"
#include "coopnav/camera/frame_convert.hpp"
#include "coopnav/camera/v4l2_sink.hpp"
#include "coopnav/camera/v4l2_source.hpp"
#include "coopnav/rt/frame_exchange.hpp"

using coopnav::camera::CaptureStats;
using coopnav::camera::CaptureThread;
using coopnav::camera::PixelFormat;
using coopnav::camera::V4l2Sink;
using coopnav::camera::V4l2SinkSpec;
using coopnav::camera::V4l2Source;
using coopnav::camera::V4l2Spec;
using coopnav::rt::CameraFrame;
using coopnav::rt::FrameExchange;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

namespace {

constexpr int kSkipExitCode = 77;
constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr int kBandRows = 16;     // the top rows: the number blocks
constexpr int kBlockCols = 32;    // one bit per block, an even width (no chroma pair straddles two)
constexpr int kCounterBits = 16;  // blocks 0..15: the frame counter
constexpr int kStreamBits = 4;    // blocks 16..19: the stream number
// Worst channel error of a decoded frame against the frame written: gray
// keeps +-2 through YUYV (frame_convert.hpp), plus 1 for BGR2GRAY's rounding
// of the decoded BGR; a smooth colour gradient keeps a few levels.
constexpr double kGrayTolerance = 3.0;
constexpr double kBgrTolerance = 6.0;

// The two loopback devices, or an empty list (and `why`).
std::vector<std::string> loopback_devices(std::string& why) {
  if (const char* env = std::getenv("COOPNAV_V4L2_LOOP_DEVICES"); env != nullptr && *env != '\0') {
    std::vector<std::string> out;
    std::string list = env;
    for (std::size_t at = 0; at <= list.size();) {
      const std::size_t comma = std::min(list.find(',', at), list.size());
      if (comma > at) out.push_back(list.substr(at, comma - at));
      at = comma + 1;
    }
    if (out.size() >= 2) return out;
    why = "COOPNAV_V4L2_LOOP_DEVICES names fewer than two devices";
    return {};
  }
  std::vector<std::string> found(2);
  if (DIR* dir = ::opendir("/sys/class/video4linux"); dir != nullptr) {
    while (const dirent* e = ::readdir(dir)) {
      const std::string node = e->d_name;
      if (node.rfind("video", 0) != 0) continue;
      std::ifstream name_file("/sys/class/video4linux/" + node + "/name");
      std::string name;
      std::getline(name_file, name);
      if (name == "coopnav-twin-0") found[0] = "/dev/" + node;
      if (name == "coopnav-twin-1") found[1] = "/dev/" + node;
    }
    ::closedir(dir);
  }
  if (!found[0].empty() && !found[1].empty()) return found;
  if (const char* missing = std::getenv("COOPNAV_VM_V4L2_MISSING"); missing != nullptr) {
    why = std::string("the VM has no V4L2 loopback devices: ") + missing;
  } else {
    why =
        "no V4L2 devices labelled coopnav-twin-0 and coopnav-twin-1 in /sys/class/video4linux (run it through "
        "`tools/hil-run --v4l2`, which boots tools/vcan-vm --v4l2, or load v4l2loopback devices=2 "
        "card_label=coopnav-twin-0,coopnav-twin-1 exclusive_caps=1,1)";
  }
  return {};
}

const std::vector<std::string>& devices() {
  static const std::vector<std::string> list = [] {
    std::string why;
    std::vector<std::string> d = loopback_devices(why);
    if (d.empty()) {
      std::printf("\nSKIP: hil_v4l2_loopback: %s\n", why.c_str());
      std::fflush(stdout);
      std::exit(kSkipExitCode);
    }
    return d;
  }();
  return list;
}

// Below the number band: a smooth gradient (no colour edge for YUYV's shared
// chroma to blur), the same in every frame; built once per format.
const cv::Mat& background(PixelFormat format) {
  static const std::array<cv::Mat, 2> images = [] {
    cv::Mat gray(kHeight, kWidth, CV_8UC1), bgr(kHeight, kWidth, CV_8UC3);
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        gray.at<uchar>(y, x) = static_cast<uchar>((x * 255 / (kWidth - 1) + y / 4) % 256);
        bgr.at<cv::Vec3b>(y, x) =
            cv::Vec3b(static_cast<uchar>(x * 255 / (kWidth - 1)), static_cast<uchar>(y * 255 / (kHeight - 1)),
                      static_cast<uchar>((x + y) * 255 / (kWidth + kHeight - 2)));
      }
    }
    return std::array<cv::Mat, 2>{gray, bgr};
  }();
  return images[format == PixelFormat::kGray ? 0 : 1];
}

// Frame `counter` of stream `stream` into `m` (the background's size and
// type; no allocation then): the background, and on top the counter and the
// stream number as black/white blocks, one bit each.
void draw_frame(std::uint32_t counter, int stream, PixelFormat format, cv::Mat& m) {
  background(format).copyTo(m);
  for (int block = 0; block < kCounterBits + kStreamBits; ++block) {
    const bool bit =
        block < kCounterBits ? ((counter >> block) & 1U) != 0 : ((stream >> (block - kCounterBits)) & 1) != 0;
    m(cv::Rect(block * kBlockCols, 0, kBlockCols, kBandRows)).setTo(cv::Scalar::all(bit ? 255 : 0));
  }
}

cv::Mat make_frame(std::uint32_t counter, int stream, PixelFormat format) {
  cv::Mat m;
  draw_frame(counter, stream, format, m);
  return m;
}

struct Decoded {
  std::uint32_t counter = 0;
  int stream = 0;
};

Decoded decode(const cv::Mat& image) {
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else {
    gray = image;
  }
  Decoded d;
  for (int block = 0; block < kCounterBits + kStreamBits; ++block) {
    const cv::Rect centre(block * kBlockCols + 8, 4, kBlockCols - 16, kBandRows - 8);
    const bool bit = cv::mean(gray(centre))[0] > 128.0;
    if (!bit) continue;
    if (block < kCounterBits) {
      d.counter |= 1U << block;
    } else {
      d.stream |= 1 << (block - kCounterBits);
    }
  }
  return d;
}

double worst_error(const cv::Mat& got, std::uint32_t counter, int stream, PixelFormat format) {
  return cv::norm(got, make_frame(counter, stream, format), cv::NORM_INF);
}

// Writes frames 1..count of one stream to a device: frame 1 in the
// constructor (a v4l2loopback device with exclusive_caps=1 becomes a capture
// device only once written to), the rest from a thread it starts, at `fps`.
// A reader must be opened while the writer runs: OpenCV's V4L2 backend drops
// the first frame it dequeues and V4l2Source's constructor reads the next
// one. With `reader_seen` (lockstep), frame n is also held back until the
// reader has seen frame n - 2: the writer is never more than two frames
// ahead, so v4l2loopback (which skips a reader more than two frames behind
// ahead to the newest) delivers every frame, whatever the machine's speed.
// The sink stays open until the writer is destroyed.
class FrameWriter {
 public:
  FrameWriter(const std::string& device, int stream, PixelFormat format, int fps, std::uint32_t count,
              const std::atomic<std::uint32_t>* reader_seen = nullptr)
      : sink_(spec(device, fps)),
        stream_(stream),
        format_(format),
        fps_(fps),
        count_(count),
        reader_seen_(reader_seen) {
    written_.store(1);
    sink_.write(make_frame(1, stream_, format_));
    thread_ = std::thread([this] { run(); });
  }
  ~FrameWriter() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  void join() {
    if (thread_.joinable()) thread_.join();
  }
  // Frames handed to the driver, the one being written included (so a
  // reader never sees a counter above it).
  std::uint32_t written() const { return written_.load(); }
  double seconds() const { return seconds_.load(); }
  const std::string& error() const { return error_; }  // after join()
  V4l2Sink& sink() { return sink_; }

 private:
  static V4l2SinkSpec spec(const std::string& device, int fps) {
    V4l2SinkSpec s;
    s.name = "hil writer";
    s.device = device;
    s.width_px = kWidth;
    s.height_px = kHeight;
    s.fps = fps;
    return s;
  }
  void run() {
    const auto start = Clock::now();
    try {
      for (std::uint32_t n = 2; n <= count_ && !stop_.load(); ++n) {
        draw_frame(n, stream_, format_, frame_);
        std::this_thread::sleep_until(start + (n - 1) * std::chrono::microseconds(1'000'000 / fps_));
        const auto give_up = Clock::now() + 30s;
        while (reader_seen_ != nullptr && reader_seen_->load() + 2 < n && !stop_.load()) {
          if (Clock::now() > give_up) throw std::runtime_error("the reader saw no frame for 30 s");
          std::this_thread::sleep_for(1ms);
        }
        written_.store(n);
        sink_.write(frame_);
      }
    } catch (const std::exception& e) {
      error_ = e.what();
    }
    seconds_.store(std::chrono::duration<double>(Clock::now() - start).count());
  }

  V4l2Sink sink_;
  int stream_;
  PixelFormat format_;
  int fps_;
  std::uint32_t count_;
  const std::atomic<std::uint32_t>* reader_seen_;
  cv::Mat frame_;  // the writer thread's
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint32_t> written_{0};
  std::atomic<double> seconds_{0.0};
  std::string error_;
};

V4l2Spec source_spec(const std::string& key, const std::string& device) { return {key, device, kWidth, kHeight}; }

std::string text(const char* what, std::uint64_t a, std::uint64_t b) {
  return std::string(what) + ": " + std::to_string(a) + " vs " + std::to_string(b);
}

}  // namespace

TEST_GROUP(V4l2LoopbackHil) {
  // Every test needs the two devices: without them the program exits 77 here.
  const std::vector<std::string>& loop_devices = devices();
};

TEST(V4l2LoopbackHil, V4l2SourceGetsEveryFrameInOrderWithItsPixels) {
  // Lockstep (FrameWriter): every frame written after the source's
  // constructor must arrive, once each, in order.
  constexpr std::uint32_t kFrames = 40;
  std::atomic<std::uint32_t> seen{0};
  FrameWriter writer(devices()[0], 1, PixelFormat::kBgr, 10, kFrames, &seen);
  V4l2Source source(source_spec("camera_marker.device", devices()[0]));  // consumes the first frames itself
  seen.store(writer.written());
  std::uint32_t first = 0, last = 0, received = 0;
  double worst = 0.0;
  cv::Mat raw;
  const auto deadline = Clock::now() + 120s;
  while (last < kFrames && Clock::now() < deadline) {
    if (!source.read(raw)) break;
    LONGS_EQUAL(kHeight, raw.rows);
    LONGS_EQUAL(kWidth, raw.cols);
    LONGS_EQUAL(CV_8UC3, raw.type());
    const Decoded d = decode(raw);
    LONGS_EQUAL(1, d.stream);
    CHECK_TEXT(d.counter <= writer.written(), text("a frame not written yet", d.counter, writer.written()).c_str());
    if (first == 0) {
      first = d.counter;
    } else {
      CHECK_TEXT(d.counter == last + 1, text("frame order (this, previous)", d.counter, last).c_str());
    }
    last = d.counter;
    seen.store(std::max(last, seen.load()));
    ++received;
    const double e = worst_error(raw, d.counter, d.stream, PixelFormat::kBgr);
    worst = std::max(worst, e);
    CHECK_TEXT(e <= kBgrTolerance, ("frame " + std::to_string(d.counter) + ": worst channel error " +
                                    std::to_string(e) + " > " + std::to_string(kBgrTolerance))
                                       .c_str());
  }
  writer.join();
  STRCMP_EQUAL("", writer.error().c_str());
  std::printf(
      "\n  frames %u..%u read, %u of %u (the first ones went to the source's start), worst channel error %.0f\n", first,
      last, received, kFrames, worst);
  LONGS_EQUAL(kFrames, last);                  // the last frame arrived
  LONGS_EQUAL(kFrames - first + 1, received);  // and every one before it since the first, once
  CHECK_TEXT(first <= 4, text("the first frame read (at most the 4th)", first, 4).c_str());
}

TEST(V4l2LoopbackHil, TwoCamerasThroughCaptureThreadsAndNoFramesOnceTheWritersStop) {
  constexpr std::uint32_t kFrames = 30;
  // Like `coopnav run`: the floor camera gray, the marker camera BGR.
  const PixelFormat formats[2] = {PixelFormat::kGray, PixelFormat::kBgr};
  const double tolerance[2] = {kGrayTolerance, kBgrTolerance};
  FrameWriter w0(devices()[0], 2, formats[0], 5, kFrames);
  FrameWriter w1(devices()[1], 3, formats[1], 5, kFrames);
  V4l2Source s0(source_spec("camera_floor.device", devices()[0]));
  V4l2Source s1(source_spec("camera_marker.device", devices()[1]));
  FrameExchange x0(kHeight, kWidth, coopnav::camera::cv_type_of(formats[0]));
  FrameExchange x1(kHeight, kWidth, coopnav::camera::cv_type_of(formats[1]));
  CaptureThread c0(s0, formats[0], x0);
  CaptureThread c1(s1, formats[1], x1);
  FrameExchange* exchanges[2] = {&x0, &x1};
  c0.start();
  c1.start();
  std::uint32_t last[2] = {0, 0}, taken[2] = {0, 0};
  const int streams[2] = {2, 3};
  auto take = [&](int i) {
    const CameraFrame* f = exchanges[i]->acquire();
    if (f == nullptr) return false;
    const Decoded d = decode(f->image);
    LONGS_EQUAL(streams[i], d.stream);  // each reader gets its own device's frames
    CHECK_TEXT(d.counter > last[i], text("frame order (this, previous)", d.counter, last[i]).c_str());
    const double e = worst_error(f->image, d.counter, d.stream, formats[i]);
    CHECK_TEXT(e <= tolerance[i], ("camera " + std::to_string(i) + " frame " + std::to_string(d.counter) +
                                   ": worst channel error " + std::to_string(e))
                                      .c_str());
    last[i] = d.counter;
    ++taken[i];
    return true;
  };
  const auto deadline = Clock::now() + 60s;
  while ((last[0] < kFrames || last[1] < kFrames) && Clock::now() < deadline) {
    const bool any = take(0) | take(1);
    if (!any) std::this_thread::sleep_for(5ms);
  }
  w0.join();
  w1.join();
  STRCMP_EQUAL("", w0.error().c_str());
  STRCMP_EQUAL("", w1.error().c_str());
  LONGS_EQUAL(kFrames, last[0]);
  LONGS_EQUAL(kFrames, last[1]);
  // The writers stopped (their devices stay open): nothing new arrives.
  std::this_thread::sleep_for(500ms);
  const CaptureStats before[2] = {c0.stats(), c1.stats()};
  std::this_thread::sleep_for(3s);
  const CaptureStats after[2] = {c0.stats(), c1.stats()};
  for (int i = 0; i < 2; ++i) {
    std::printf("\n  camera %d: %llu frames published, %u taken, %llu read failures, %llu convert errors", i,
                static_cast<unsigned long long>(after[i].frames_published), taken[i],
                static_cast<unsigned long long>(after[i].read_failures),
                static_cast<unsigned long long>(after[i].convert_errors));
    CHECK_TEXT(after[i].frames_published == before[i].frames_published,
               text("frames published after the writer stopped (after, before)", after[i].frames_published,
                    before[i].frames_published)
                   .c_str());
    CHECK(exchanges[i]->acquire() == nullptr);
    LONGS_EQUAL(0, after[i].convert_errors);
    // Every frame but the one V4l2Source's constructor read, at most once.
    CHECK_TEXT(after[i].frames_published <= kFrames - 1,
               text("published, written", after[i].frames_published, kFrames - 1).c_str());
    CHECK(after[i].frames_published >= taken[i]);
  }
  std::printf("\n");
  // Frames keep coming while the capture threads stop, so that stop() need
  // not wait for OpenCV's select() timeout (10 s) in a read.
  std::atomic<bool> stopped{false};
  std::thread waker([&] {
    cv::Mat f0 = make_frame(kFrames + 1, 2, formats[0]), f1 = make_frame(kFrames + 1, 3, formats[1]);
    while (!stopped.load()) {
      w0.sink().write(f0);
      w1.sink().write(f1);
      std::this_thread::sleep_for(50ms);
    }
  });
  c0.stop();
  c1.stop();
  stopped.store(true);
  waker.join();
}

TEST(V4l2LoopbackHil, FramesPerSecondThroughTheLoopbackAt60Asked) {
  // Behaviour, not timing (the VM may run under software emulation): a writer
  // asking for 60 frames/s, a reader beside it; the rates are printed. The
  // reader may be skipped ahead (when slower than the writer), never back.
  constexpr std::uint32_t kFrames = 150;
  FrameWriter writer(devices()[1], 4, PixelFormat::kBgr, 60, kFrames);
  V4l2Source source(source_spec("camera_marker.device", devices()[1]));
  const auto start = Clock::now();
  std::uint32_t last = 0, received = 0;
  cv::Mat raw;
  while (last < kFrames && Clock::now() < start + 90s) {
    if (!source.read(raw)) break;
    const Decoded d = decode(raw);
    LONGS_EQUAL(4, d.stream);
    CHECK_TEXT(d.counter > last, text("frame order (this, previous)", d.counter, last).c_str());
    last = d.counter;
    ++received;
  }
  const double read_s = std::chrono::duration<double>(Clock::now() - start).count();
  writer.join();
  STRCMP_EQUAL("", writer.error().c_str());
  std::printf(
      "\n  640x480 YUYV, 60 frames/s asked: writer %.1f frames/s (BGR -> YUYV + write); reader %u of %u frames in %.2f "
      "s = "
      "%.1f frames/s (read + YUYV -> BGR)\n",
      (kFrames - 1) / std::max(writer.seconds(), 1e-6), received, kFrames, read_s, received / std::max(read_s, 1e-6));
  CHECK(received > 1);
  LONGS_EQUAL(kFrames, last);
}

TEST(V4l2LoopbackHil, ASecondWriterOnAFedDeviceIsRefusedByName) {
  FrameWriter writer(devices()[0], 6, PixelFormat::kGray, 10, 1);
  try {
    V4l2SinkSpec s;
    s.name = "twin.camera_floor";
    s.device = devices()[0];
    V4l2Sink second(s);
    FAIL("a second writer was accepted");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    CHECK_TEXT(m.rfind("twin.camera_floor '" + devices()[0] + "': is not a V4L2 video output", 0) == 0, m.c_str());
  }
  // A frame of the wrong size is refused by name too, and the sink goes on.
  try {
    writer.join();
    writer.sink().write(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0)));
    FAIL("a 320x240 frame was written as 640x480");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    CHECK_TEXT(m.rfind("hil writer '" + devices()[0] + "': cannot write a 320x240 frame", 0) == 0, m.c_str());
  }
  writer.sink().write(make_frame(2, 6, PixelFormat::kGray));
  LONGS_EQUAL(2, writer.sink().frames_written());
}

TEST(V4l2LoopbackHil, V4l2CtlSeesTwoDevicesAnd640x480Yuyv) {
  if (coopnav::hil::run({"sh", "-c", "command -v v4l2-ctl"}, 10s).status.exit_code != 0) {
    std::printf("\n  (v4l2-ctl not installed: this judge skipped; tools/setup installs v4l-utils)\n");
    return;
  }
  const coopnav::hil::RunResult list = coopnav::hil::run({"v4l2-ctl", "--list-devices"}, 20s);
  CHECK_TEXT(list.output.find("coopnav-twin-0") != std::string::npos, list.output.c_str());
  CHECK_TEXT(list.output.find("coopnav-twin-1") != std::string::npos, list.output.c_str());
  FrameWriter writer(devices()[0], 7, PixelFormat::kBgr, 10, 1);
  const coopnav::hil::RunResult formats =
      coopnav::hil::run({"v4l2-ctl", "-d", devices()[0], "--list-formats-ext", "--get-fmt-video"}, 20s);
  std::printf("\n%s", formats.output.c_str());
  CHECK_TEXT(formats.status.success(), formats.output.c_str());
  CHECK_TEXT(formats.output.find("'YUYV'") != std::string::npos, formats.output.c_str());
  CHECK_TEXT(formats.output.find("640x480") != std::string::npos, formats.output.c_str());
  CHECK_TEXT(formats.output.find("Width/Height      : 640/480") != std::string::npos, formats.output.c_str());
}
