// FramedSocket's write queue: the frames one handler queues go out whole, in order, in one gathered write.
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/read.hpp>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "rcrs_protocol/framed_socket.h"

namespace rcrs {
namespace {

using boost::asio::ip::tcp;

/// A frame of the protocol's shape: a 4-byte big-endian length, then `n` bytes of `fill`.
std::vector<std::uint8_t> frame(std::uint8_t fill, std::size_t n) {
  std::vector<std::uint8_t> f{static_cast<std::uint8_t>(n >> 24), static_cast<std::uint8_t>(n >> 16),
                              static_cast<std::uint8_t>(n >> 8), static_cast<std::uint8_t>(n)};
  f.insert(f.end(), n, fill);
  return f;
}

/// A connected pair on 127.0.0.1: `ours` wrapped in a FramedSocket, `peer` a plain socket.
struct Pair {
  boost::asio::io_context io;
  std::shared_ptr<FramedSocket> ours;
  tcp::socket peer{io};
  explicit Pair(FramedSocket::Handlers handlers = {}) {
    tcp::acceptor acceptor(io, tcp::endpoint(boost::asio::ip::address_v4::loopback(), 0));
    tcp::socket client(io);
    client.connect(acceptor.local_endpoint());
    acceptor.accept(peer);
    ours = FramedSocket::create(std::move(client), 1 << 20, nullptr, "test");
    ours->start(std::move(handlers));
  }
  /// Runs handlers one at a time until `done` (the socket's read loop keeps the context busy), at most 5 s.
  template <typename F>
  void run_until(F done) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!done() && std::chrono::steady_clock::now() < end) io.run_one_for(std::chrono::milliseconds(50));
    ASSERT_TRUE(done()) << "not done within 5 s";
  }
  /// Reads exactly `n` bytes from the peer side.
  std::vector<std::uint8_t> read_peer(std::size_t n) {
    std::vector<std::uint8_t> got(n);
    boost::asio::read(peer, boost::asio::buffer(got));
    return got;
  }
};

TEST(FramedSocket, FramesQueuedInOneHandlerGoOutInOneWriteWholeAndInOrder) {
  Pair p;
  const std::vector<std::vector<std::uint8_t>> frames{frame('a', 10), frame('b', 3000), frame('c', 1)};
  boost::asio::post(p.io, [&] {
    for (const auto& f : frames) p.ours->send_frame(f);
    EXPECT_EQ(p.ours->writes(), 0u) << "the write waits for the end of the handler";
  });
  p.run_until([&] { return p.ours->frames_sent() == 3; });
  EXPECT_EQ(p.ours->frames_sent(), 3u);
  EXPECT_EQ(p.ours->writes(), 1u);
  EXPECT_EQ(p.ours->queued(), 0u);
  EXPECT_EQ(p.ours->queued_bytes(), 0u);
  std::vector<std::uint8_t> expected;
  for (const auto& f : frames) expected.insert(expected.end(), f.begin(), f.end());
  EXPECT_EQ(p.read_peer(expected.size()), expected);
}

TEST(FramedSocket, FlushStartsTheWriteInsideTheHandlerLaterFramesFollowInTheNext) {
  Pair p;
  boost::asio::post(p.io, [&] {
    p.ours->send_frame(frame('p', 6));
    p.ours->send_frame(frame('q', 9));
    p.ours->flush();
    EXPECT_EQ(p.ours->writes(), 1u) << "flush() writes at once";
    p.ours->flush();  // a write is under way: nothing more
    EXPECT_EQ(p.ours->writes(), 1u);
    p.ours->send_frame(frame('r', 2));  // queued behind the write under way
  });
  p.run_until([&] { return p.ours->frames_sent() == 3; });
  EXPECT_EQ(p.ours->writes(), 2u);
  std::vector<std::uint8_t> expected = frame('p', 6);
  for (const auto& f : {frame('q', 9), frame('r', 2)}) expected.insert(expected.end(), f.begin(), f.end());
  EXPECT_EQ(p.read_peer(expected.size()), expected);
}

TEST(FramedSocket, FramesOfSeparateHandlersAreEachWritten) {
  Pair p;
  boost::asio::post(p.io, [&] { p.ours->send_frame(frame('x', 5)); });
  p.run_until([&] { return p.ours->frames_sent() == 1; });
  boost::asio::post(p.io, [&] { p.ours->send_frame(frame('y', 7)); });
  p.run_until([&] { return p.ours->frames_sent() == 2; });
  EXPECT_EQ(p.ours->frames_sent(), 2u);
  EXPECT_EQ(p.ours->writes(), 2u);
  std::vector<std::uint8_t> expected = frame('x', 5);
  const auto y = frame('y', 7);
  expected.insert(expected.end(), y.begin(), y.end());
  EXPECT_EQ(p.read_peer(expected.size()), expected);
}

TEST(FramedSocket, CloseAfterWritesDeliversEveryFrameOfTheHandlerThenEnds) {
  bool closed = false;
  Pair p({.on_frame = {}, .on_error = {}, .on_close = [&] { closed = true; }});
  boost::asio::post(p.io, [&] {
    p.ours->send_frame(frame('s', 20));
    p.ours->send_frame(frame('t', 2));
    p.ours->close_after_writes();
    p.ours->send_frame(frame('u', 2));  // after the close: dropped
  });
  p.io.run();
  EXPECT_TRUE(closed);
  EXPECT_EQ(p.ours->frames_sent(), 2u);
  std::vector<std::uint8_t> expected = frame('s', 20);
  const auto t = frame('t', 2);
  expected.insert(expected.end(), t.begin(), t.end());
  std::vector<std::uint8_t> got(expected.size() + 16);
  boost::system::error_code ec;
  const std::size_t n = boost::asio::read(p.peer, boost::asio::buffer(got), ec);
  EXPECT_EQ(ec, boost::asio::error::eof) << "the socket is shut down after the last queued frame";
  got.resize(n);
  EXPECT_EQ(got, expected);
}

TEST(FramedSocket, CloseBeforeTheWriteRunsDropsTheQueueAndWritesNothing) {
  Pair p;
  boost::asio::post(p.io, [&] {
    p.ours->send_frame(frame('z', 4));
    p.ours->close();
  });
  p.io.run();
  EXPECT_EQ(p.ours->writes(), 0u);
  EXPECT_EQ(p.ours->frames_sent(), 0u);
  std::vector<std::uint8_t> got(8);
  boost::system::error_code ec;
  const std::size_t n = boost::asio::read(p.peer, boost::asio::buffer(got), ec);
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(ec, boost::asio::error::eof);
}

}  // namespace
}  // namespace rcrs
