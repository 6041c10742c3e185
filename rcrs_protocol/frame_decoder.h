#pragma once
/// @file A socket-free decoder of the RCRS frame stream (rcrs-protocol.md §1): 4-byte big-endian signed
/// length, then that many body bytes, one MessageProto per frame.
///
/// Usage: `feed()` whatever bytes arrived (any chunking), then call `next()` until it answers kNeedMore (or
/// kError). A negative length or one above the maximum puts the decoder in a sticky error state with a
/// message; it then ignores further input until `reset()`. Memory: the decoder buffers at most one partial
/// frame plus the unconsumed input, and never reserves an announced length before checking it against the
/// maximum, so a hostile header cannot make it allocate beyond the cap.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace rcrs {

/// Incremental frame splitter; not thread-safe.
class FrameDecoder {
 public:
  /// Default maximum body size: 64 MiB.
  static constexpr std::size_t kDefaultMaxFrame = std::size_t{64} << 20;
  /// Size of the length prefix.
  static constexpr std::size_t kHeaderSize = 4;

  /// What `next()` found.
  enum class Status {
    kFrame,     ///< A complete frame body was returned.
    kNeedMore,  ///< Not enough input for a whole frame yet.
    kError,     ///< The stream is bad (see error()); sticky until reset().
  };

  /// A decoder accepting bodies of at most `max_frame` bytes.
  explicit FrameDecoder(std::size_t max_frame = kDefaultMaxFrame);

  /// Appends input bytes (ignored in the error state).
  void feed(std::span<const std::uint8_t> bytes);
  /// Pulls the next complete frame body into `body` (replacing its content).
  Status next(std::vector<std::uint8_t>& body);

  /// True in the error state.
  bool failed() const { return failed_; }
  /// The error message ("frame length -5 is negative", "frame length 70000000 exceeds the maximum 67108864").
  const std::string& error() const { return error_; }
  /// True when the error was an oversized (rather than negative) length.
  bool oversized() const { return oversized_; }
  /// Bytes buffered but not yet returned as frames.
  std::size_t buffered() const { return buf_.size() - pos_; }
  /// True when no partial frame is pending (a clean place for the stream to end).
  bool idle() const { return buffered() == 0; }
  /// Capacity of the internal buffer, for tests of the allocation bound.
  std::size_t buffer_capacity() const { return buf_.capacity(); }
  /// The maximum body size.
  std::size_t max_frame() const { return max_frame_; }
  /// Frames returned so far.
  std::uint64_t frames() const { return frames_; }
  /// Drops all input and clears the error state.
  void reset();

 private:
  bool check_header();
  void compact();

  std::size_t max_frame_;
  std::vector<std::uint8_t> buf_;
  std::size_t pos_ = 0;
  bool failed_ = false;
  bool oversized_ = false;
  std::string error_;
  std::uint64_t frames_ = 0;
};

/// Reads a big-endian int32 (4 bytes at `p`).
std::int32_t read_be32(const std::uint8_t* p);
/// Writes a big-endian int32 to 4 bytes at `p`.
void write_be32(std::int32_t v, std::uint8_t* p);

}  // namespace rcrs
