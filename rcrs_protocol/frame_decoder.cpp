#include "rcrs_protocol/frame_decoder.h"

#include <algorithm>

namespace rcrs {

namespace {
/// Buffers above this size are released after use rather than kept as spare capacity: a cycle's frames are
/// well below it, the map's KAConnectOK (300 KB on Sakae) is not, and 48 connections each keeping one such
/// buffer in the decoder and one in the socket's body held 31 MB of a Sakae team's peak heap (issue 11).
constexpr std::size_t kKeepCapacity = std::size_t{64} << 10;
}  // namespace

std::int32_t read_be32(const std::uint8_t* p) {
  const std::uint32_t u = (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) |
                          (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
  return static_cast<std::int32_t>(u);
}

void write_be32(std::int32_t v, std::uint8_t* p) {
  const auto u = static_cast<std::uint32_t>(v);
  p[0] = static_cast<std::uint8_t>(u >> 24);
  p[1] = static_cast<std::uint8_t>(u >> 16);
  p[2] = static_cast<std::uint8_t>(u >> 8);
  p[3] = static_cast<std::uint8_t>(u);
}

FrameDecoder::FrameDecoder(std::size_t max_frame) : max_frame_(max_frame) {}

void FrameDecoder::reset() {
  buf_.clear();
  buf_.shrink_to_fit();
  pos_ = 0;
  failed_ = false;
  oversized_ = false;
  error_.clear();
}

void FrameDecoder::compact() {
  if (pos_ == 0) return;
  if (pos_ == buf_.size()) {
    buf_.clear();
  } else {
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(pos_));
  }
  pos_ = 0;
}

bool FrameDecoder::check_header() {
  if (buffered() < kHeaderSize) return true;
  const std::int32_t len = read_be32(buf_.data() + pos_);
  if (len < 0) {
    failed_ = true;
    error_ = "frame length " + std::to_string(len) + " is negative";
  } else if (static_cast<std::uint64_t>(len) > max_frame_) {
    failed_ = true;
    oversized_ = true;
    error_ = "frame length " + std::to_string(len) + " exceeds the maximum " + std::to_string(max_frame_);
  }
  if (failed_) {
    buf_.clear();
    buf_.shrink_to_fit();
    pos_ = 0;
  }
  return !failed_;
}

void FrameDecoder::feed(std::span<const std::uint8_t> bytes) {
  if (failed_ || bytes.empty()) return;
  // Drop consumed bytes first, so the buffer holds only the pending frame plus this input.
  compact();
  // Validate a header as soon as it is complete, before buffering what follows it.
  if (buf_.size() < kHeaderSize && buf_.size() + bytes.size() >= kHeaderSize) {
    const std::size_t head = kHeaderSize - buf_.size();
    buf_.insert(buf_.end(), bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(head));
    if (!check_header()) return;
    bytes = bytes.subspan(head);
  }
  const std::size_t needed = buf_.size() + bytes.size();
  if (buf_.size() >= kHeaderSize && needed > buf_.capacity()) {
    // The pending frame's length is known and below the cap. Grow geometrically, but never past that frame
    // (unless this input itself reaches beyond it), so capacity stays within the cap.
    const std::size_t total = kHeaderSize + static_cast<std::size_t>(read_be32(buf_.data()));
    std::size_t want = std::max(needed, 2 * buf_.capacity());
    want = needed <= total ? std::min(want, total) : needed;
    buf_.reserve(want);
  }
  buf_.insert(buf_.end(), bytes.begin(), bytes.end());
}

FrameDecoder::Status FrameDecoder::next(std::vector<std::uint8_t>& body) {
  if (failed_) return Status::kError;
  if (buffered() < kHeaderSize) return Status::kNeedMore;
  if (!check_header()) return Status::kError;
  const auto len = static_cast<std::size_t>(read_be32(buf_.data() + pos_));
  if (buffered() - kHeaderSize < len) return Status::kNeedMore;
  const auto* start = buf_.data() + pos_ + kHeaderSize;
  body.assign(start, start + len);
  pos_ += kHeaderSize + len;
  ++frames_;
  if (pos_ == buf_.size()) {
    buf_.clear();
    pos_ = 0;
    // After a big frame, give its memory back: the buffer must not stay as large as the largest frame seen.
    if (buf_.capacity() > kKeepCapacity) buf_.shrink_to_fit();
  }
  return Status::kFrame;
}

}  // namespace rcrs
