// libFuzzer target over the frame decoder and the message decoder (rcrs_protocol).
//
// The input is treated two ways: (1) as a stream of frames, fed to a FrameDecoder in chunks whose sizes come
// from the first input byte, each complete frame decoded as a message; (2) as one MessageProto body. Every
// message that decodes is re-encoded, and the re-encoding must decode to a message that encodes to the same
// bytes (encode ∘ decode is idempotent). A crash, a sanitizer report or a broken idempotence is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "rcrs_protocol/frame_decoder.h"
#include "rcrs_protocol/messages.h"

namespace {

void check_round_trip(std::span<const std::uint8_t> body) {
  auto decoded = rcrs::decode_body(body);
  if (!decoded) {
    (void)decoded.error().what.size();
    return;
  }
  const rcrs::Bytes once = rcrs::encode_body(*decoded);
  auto again = rcrs::decode_body(once);
  if (!again) std::abort();  // our own encoding must decode
  if (rcrs::encode_body(*again) != once) std::abort();
  (void)rcrs::message_urn(*again);
  (void)rcrs::agent_id_of(*again);
  (void)rcrs::is_action_command(*again);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> input(data, size);

  // (1) a frame stream, small cap so oversized lengths are exercised too.
  rcrs::FrameDecoder decoder(size > 0 && (data[0] & 1) ? 4096 : rcrs::FrameDecoder::kDefaultMaxFrame);
  const std::size_t chunk = size > 0 ? std::size_t{data[0]} % 17 + 1 : 1;
  rcrs::Bytes body;
  for (std::size_t p = 0; p < size; p += chunk) {
    decoder.feed(input.subspan(p, std::min(chunk, size - p)));
    while (decoder.next(body) == rcrs::FrameDecoder::Status::kFrame) {
      if (body.size() > decoder.max_frame()) std::abort();
      check_round_trip(body);
    }
    if (decoder.buffer_capacity() > decoder.max_frame() + 4 + 2 * chunk + 64)
      std::abort();  // the allocation cap
  }

  // (2) the whole input as a body, and as a whole frame.
  check_round_trip(input);
  (void)rcrs::decode_frame(input);
  (void)rcrs::peek_message_urn(input);
  return 0;
}
