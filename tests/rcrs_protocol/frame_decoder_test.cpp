// The socket-free frame decoder: any chunking, many frames per buffer, truncation, negative, oversized and
// garbage lengths, and the allocation bound.
#include "rcrs_protocol/frame_decoder.h"

#include <gtest/gtest.h>

#include <random>

#include "rcrs_protocol/messages.h"
#include "test_util.h"

namespace rcrs {
namespace {

std::vector<Message> sample_messages() {
  return {AKConnect{1, 2, "fb", {4364}}, AKRest{.agent_id = 1, .time = 1}, Shutdown{},
          AKSpeak{.agent_id = 3, .time = 4, .channel = 1, .message = Bytes(300, 'x')},
          KAConnectError{1, "No more agents"}};
}

Bytes stream_of(const std::vector<Message>& ms) {
  Bytes s;
  for (const auto& m : ms) append_frame(m, s);
  return s;
}

std::vector<Bytes> drain(FrameDecoder& d) {
  std::vector<Bytes> out;
  Bytes body;
  while (d.next(body) == FrameDecoder::Status::kFrame) out.push_back(body);
  return out;
}

TEST(FrameDecoder, ManyFramesInOneBuffer) {
  const auto ms = sample_messages();
  FrameDecoder d;
  d.feed(stream_of(ms));
  const auto frames = drain(d);
  ASSERT_EQ(frames.size(), ms.size());
  for (std::size_t i = 0; i < ms.size(); ++i) {
    auto r = decode_body(frames[i]);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(*r, ms[i]);
  }
  EXPECT_TRUE(d.idle());
  EXPECT_FALSE(d.failed());
  EXPECT_EQ(d.frames(), ms.size());
}

TEST(FrameDecoder, SplitAtEveryByteBoundary) {
  const auto ms = sample_messages();
  const Bytes s = stream_of(ms);
  for (std::size_t cut = 0; cut <= s.size(); ++cut) {
    SCOPED_TRACE(cut);
    FrameDecoder d;
    d.feed(std::span<const std::uint8_t>(s.data(), cut));
    auto frames = drain(d);
    d.feed(std::span<const std::uint8_t>(s.data() + cut, s.size() - cut));
    auto rest = drain(d);
    frames.insert(frames.end(), rest.begin(), rest.end());
    ASSERT_EQ(frames.size(), ms.size());
    EXPECT_EQ(frames.back(), encode_body(ms.back()));
    EXPECT_TRUE(d.idle());
  }
}

TEST(FrameDecoder, OneByteAtATimeAndRandomChunks) {
  const auto ms = sample_messages();
  const Bytes s = stream_of(ms);
  FrameDecoder one;
  std::vector<Bytes> frames;
  for (std::uint8_t b : s) {
    one.feed(std::span<const std::uint8_t>(&b, 1));
    auto got = drain(one);
    frames.insert(frames.end(), got.begin(), got.end());
  }
  EXPECT_EQ(frames.size(), ms.size());
  for (unsigned seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    FrameDecoder d;
    std::size_t count = 0;
    for (std::size_t p = 0; p < s.size();) {
      const std::size_t n = std::min<std::size_t>(s.size() - p, rng() % 40 + 1);
      d.feed(std::span<const std::uint8_t>(s.data() + p, n));
      p += n;
      count += drain(d).size();
    }
    EXPECT_EQ(count, ms.size());
  }
}

TEST(FrameDecoder, PartialInputWaits) {
  const Bytes f = encode_frame(AKRest{.agent_id = 1, .time = 1});
  FrameDecoder d;
  Bytes body;
  d.feed(std::span<const std::uint8_t>(f.data(), 3));
  EXPECT_EQ(d.next(body), FrameDecoder::Status::kNeedMore);
  d.feed(std::span<const std::uint8_t>(f.data() + 3, f.size() - 4));
  EXPECT_EQ(d.next(body), FrameDecoder::Status::kNeedMore);
  EXPECT_FALSE(d.idle());  // a truncated frame is pending: ending the stream here is an error for the caller
  EXPECT_EQ(d.buffered(), f.size() - 1);
  d.feed(std::span<const std::uint8_t>(f.data() + f.size() - 1, 1));
  EXPECT_EQ(d.next(body), FrameDecoder::Status::kFrame);
  EXPECT_EQ(d.next(body), FrameDecoder::Status::kNeedMore);
}

TEST(FrameDecoder, EmptyBodyIsAFrame) {
  FrameDecoder d;
  d.feed(test::hex("00 00 00 00"));
  Bytes body{1, 2, 3};
  EXPECT_EQ(d.next(body), FrameDecoder::Status::kFrame);
  EXPECT_TRUE(body.empty());
  EXPECT_EQ(decode_body(body).status(), DecodeStatus::kUnknownMessage);  // urn 0
}

TEST(FrameDecoder, NegativeLengthIsAStickyError) {
  FrameDecoder d;
  Bytes body;
  d.feed(test::hex("ff ff ff fb 01 02 03"));
  EXPECT_EQ(d.next(body), FrameDecoder::Status::kError);
  EXPECT_TRUE(d.failed());
  EXPECT_FALSE(d.oversized());
  EXPECT_EQ(d.error(), "frame length -5 is negative");
  d.feed(encode_frame(Shutdown{}));  // ignored: the stream is out of sync
  EXPECT_EQ(d.next(body), FrameDecoder::Status::kError);
  EXPECT_EQ(d.buffered(), 0u);
  d.reset();
  d.feed(encode_frame(Shutdown{}));
  EXPECT_EQ(d.next(body), FrameDecoder::Status::kFrame);
}

TEST(FrameDecoder, OversizedLengthIsRejectedBeforeAllocating) {
  FrameDecoder d(1024);
  Bytes body;
  d.feed(test::hex("00 00 04 01"));  // 1025 > 1024
  EXPECT_TRUE(d.failed());           // detected on feed, as soon as the header is complete
  EXPECT_EQ(d.next(body), FrameDecoder::Status::kError);
  EXPECT_TRUE(d.oversized());
  EXPECT_EQ(d.error(), "frame length 1025 exceeds the maximum 1024");
  EXPECT_LE(d.buffer_capacity(), 16u);

  // The default cap is 64 MiB; a header announcing 2 GiB − 1 allocates nothing near that.
  FrameDecoder big;
  EXPECT_EQ(big.max_frame(), std::size_t{64} << 20);
  big.feed(test::hex("7f ff ff ff 00 00 00 00"));
  EXPECT_EQ(big.next(body), FrameDecoder::Status::kError);
  EXPECT_LE(big.buffer_capacity(), 16u);

  // Exactly at the cap is fine.
  FrameDecoder edge(3);
  edge.feed(test::hex("00 00 00 03 08 97 02"));
  EXPECT_EQ(edge.next(body), FrameDecoder::Status::kFrame);
}

TEST(FrameDecoder, BufferNeverGrowsBeyondTheAnnouncedFrame) {
  // A 1 MiB frame fed in 1000-byte chunks: the buffer is sized once for the frame, not doubled past it.
  const std::size_t len = std::size_t{1} << 20;
  FrameDecoder d(len);
  Bytes header(4);
  write_be32(static_cast<std::int32_t>(len), header.data());
  d.feed(header);
  const Bytes chunk(1000, 0x42);
  std::size_t fed = 0;
  Bytes body;
  while (fed < len) {
    const std::size_t n = std::min(chunk.size(), len - fed);
    d.feed(std::span<const std::uint8_t>(chunk.data(), n));
    fed += n;
    EXPECT_LE(d.buffer_capacity(), len + 4);
  }
  EXPECT_EQ(d.next(body), FrameDecoder::Status::kFrame);
  EXPECT_EQ(body.size(), len);
}

TEST(FrameDecoder, ABigFrameDoesNotStayAsCapacity) {
  // A KAConnectOK-sized frame (300 KB): once it is returned, the decoder gives the memory back, while small
  // frames keep their buffer.
  const std::size_t len = 300000;
  FrameDecoder d(len);
  Bytes frame(len + 4, 0x42);
  write_be32(static_cast<std::int32_t>(len), frame.data());
  d.feed(frame);
  EXPECT_GE(d.buffer_capacity(), len);
  Bytes body;
  ASSERT_EQ(d.next(body), FrameDecoder::Status::kFrame);
  EXPECT_EQ(body.size(), len);
  EXPECT_LE(d.buffer_capacity(), std::size_t{64} << 10);
  Bytes small(1004, 0x01);
  write_be32(1000, small.data());
  d.feed(small);
  d.feed(small);
  ASSERT_EQ(d.next(body), FrameDecoder::Status::kFrame);
  EXPECT_GT(d.buffer_capacity(), 0u) << "a small frame's buffer is kept for the next";
}

TEST(FrameDecoder, GarbageGivesErrorsNotCrashes) {
  for (unsigned seed = 1; seed <= 200; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    Bytes junk(rng() % 200);
    for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
    FrameDecoder d(4096);
    d.feed(junk);
    Bytes body;
    int frames = 0;
    for (;;) {
      const auto st = d.next(body);
      if (st != FrameDecoder::Status::kFrame) break;
      ++frames;
      EXPECT_LE(body.size(), 4096u);
      (void)decode_body(body);  // any result, never a crash
    }
    EXPECT_LE(d.buffer_capacity(), junk.size() + 4096 + 4);
  }
}

TEST(FrameDecoder, BigEndianHelpers) {
  std::uint8_t b[4];
  write_be32(0x01020304, b);
  EXPECT_EQ(b[0], 1);
  EXPECT_EQ(b[3], 4);
  EXPECT_EQ(read_be32(b), 0x01020304);
  write_be32(-2, b);
  EXPECT_EQ(read_be32(b), -2);
}

}  // namespace
}  // namespace rcrs
