// UdpTransport on 127.0.0.1: round trip, rcssserver's reply-from-a-new-port handshake, timeouts,
// oversized and binary datagrams.
#include "unison/net/udp_transport.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <unordered_set>
#include <vector>

using namespace std::chrono_literals;
using unison::net::Endpoint;
using unison::net::UdpOptions;
using unison::net::UdpTransport;

namespace {

UdpTransport open_or_die(UdpOptions o = {}) {
  auto t = UdpTransport::open(o);
  EXPECT_TRUE(t.has_value()) << (t ? "" : t.error().to_string());
  return std::move(t).value();
}

}  // namespace

TEST(Endpoint, ValueSemantics) {
  Endpoint a{"127.0.0.1", 6000}, b{"127.0.0.1", 6000}, c{"127.0.0.1", 6001};
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_LT(a, c);
  std::unordered_set<Endpoint> set{a, b, c};
  EXPECT_EQ(set.size(), 2u);
  EXPECT_EQ(a.to_string(), "127.0.0.1:6000");
  EXPECT_EQ((Endpoint{"::1", 7}.to_string()), "[::1]:7");
}

TEST(UdpTransport, LoopbackRoundTrip) {
  auto server = open_or_die();
  auto client = open_or_die();
  EXPECT_EQ(server.local_endpoint().address, "127.0.0.1");
  EXPECT_NE(server.local_endpoint().port, 0);  // port 0 = ephemeral, the real port is reported
  ASSERT_TRUE(client.send(server.local_endpoint(), "(init HELIOS_A (version 18))"));
  auto got = server.receive(1000ms);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->data, "(init HELIOS_A (version 18))");
  EXPECT_EQ(got->from, client.local_endpoint());
  EXPECT_FALSE(got->truncated);
  ASSERT_TRUE(server.send(got->from, "(init l 1 before_kick_off)"));
  auto reply = client.receive(1000ms);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->data, "(init l 1 before_kick_off)");
  EXPECT_EQ(server.stats().received, 1u);
  EXPECT_EQ(client.stats().sent, 1u);
}

// rcssserver: the client's init goes to 6000 (socket A), the answer comes from a fresh per-client
// socket B, and the client sends everything after that to B.
TEST(UdpTransport, ReplyFromSecondSocket) {
  auto a = open_or_die();  // the well-known port
  auto client = open_or_die();
  ASSERT_TRUE(client.send(a.local_endpoint(), "(init T (version 18))"));
  auto init = a.receive(1000ms);
  ASSERT_TRUE(init.has_value());
  auto b = open_or_die();  // the server opens the client's own socket after init
  ASSERT_NE(b.local_endpoint(), a.local_endpoint());
  ASSERT_TRUE(b.send(init->from, "(init l 1 before_kick_off)"));
  auto reply = client.receive(1000ms);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->from, b.local_endpoint());  // the client learns B from the reply
  const Endpoint server_for_me = reply->from;
  ASSERT_TRUE(client.send(server_for_me, "(dash 100)"));
  auto cmd = b.receive(1000ms);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_EQ(cmd->data, "(dash 100)");
  EXPECT_FALSE(a.try_receive().has_value());  // nothing went to the well-known port
  std::printf("reply-port: init to %s, answered from %s\n", a.local_endpoint().to_string().c_str(),
              b.local_endpoint().to_string().c_str());
}

TEST(UdpTransport, TimeoutsAndNonBlocking) {
  auto t = open_or_die();
  EXPECT_FALSE(t.try_receive().has_value());
  EXPECT_FALSE(t.receive(30ms).has_value());  // waits, then reports the timeout as nullopt
  EXPECT_FALSE(t.receive(0ms).has_value());
}

TEST(UdpTransport, LargeBinaryAndOversizedDatagrams) {
  auto rx = open_or_die();
  auto tx = open_or_die();
  std::string binary;
  for (int i = 0; i < 20000; ++i) binary.push_back(static_cast<char>(i * 37));  // has NULs
  ASSERT_TRUE(tx.send(rx.local_endpoint(), binary));
  auto got = rx.receive(1000ms);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->data, binary);
  EXPECT_FALSE(got->truncated);

  // rcssserver-sized buffer: 8192 bytes; longer datagrams arrive cut and flagged, never overflow.
  UdpOptions small;
  small.max_datagram = 8192;
  auto rx8 = open_or_die(small);
  ASSERT_TRUE(tx.send(rx8.local_endpoint(), std::string(8192, 'x')));
  ASSERT_TRUE(tx.send(rx8.local_endpoint(), binary));
  auto exact = rx8.receive(1000ms);
  ASSERT_TRUE(exact.has_value());
  EXPECT_EQ(exact->data.size(), 8192u);
  EXPECT_FALSE(exact->truncated);
  auto cut = rx8.receive(1000ms);
  ASSERT_TRUE(cut.has_value());
  EXPECT_EQ(cut->data, binary.substr(0, 8192));
  EXPECT_TRUE(cut->truncated);
  EXPECT_EQ(rx8.stats().truncated, 1u);
  // An empty datagram is a datagram too.
  ASSERT_TRUE(tx.send(rx.local_endpoint(), ""));
  auto empty = rx.receive(1000ms);
  ASSERT_TRUE(empty.has_value());
  EXPECT_TRUE(empty->data.empty());
}

TEST(UdpTransport, BindErrorsNameTheEndpoint) {
  auto a = open_or_die();
  UdpOptions same;
  same.port = a.local_endpoint().port;
  auto b = UdpTransport::open(same);
  ASSERT_FALSE(b.has_value());
  EXPECT_NE(b.error().message.find("cannot bind 127.0.0.1:" + std::to_string(same.port)), std::string::npos)
      << b.error().message;
  UdpOptions bad;
  bad.bind_address = "no.such.host.invalid";
  auto c = UdpTransport::open(bad);
  ASSERT_FALSE(c.has_value());
  EXPECT_NE(c.error().message.find("no.such.host.invalid"), std::string::npos);
  // Sending to a closed port must not break the socket (ICMP errors are skipped and counted).
  auto closed_port = a.local_endpoint().port;
  {
    auto gone = open_or_die();
    closed_port = gone.local_endpoint().port;
  }
  ASSERT_TRUE(a.send(Endpoint{"127.0.0.1", closed_port}, "(hello)"));
  EXPECT_FALSE(a.receive(20ms).has_value());
  auto c2 = open_or_die();
  ASSERT_TRUE(c2.send(a.local_endpoint(), "still works"));
  auto got = a.receive(1000ms);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->data, "still works");
}

TEST(UdpTransport, MoveKeepsTheSocket) {
  auto a = open_or_die();
  const Endpoint ep = a.local_endpoint();
  UdpTransport moved = std::move(a);
  auto c = open_or_die();
  ASSERT_TRUE(c.send(ep, "x"));
  auto got = moved.receive(1000ms);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(moved.local_endpoint(), ep);
}

// wait_any: one ppoll over many sockets wakes up for the socket that got a datagram, and times
// out (false) when none did.
TEST(WaitAny, WakesForAnyOfManySocketsAndTimesOut) {
  std::vector<UdpTransport> sockets;
  for (int k = 0; k < 5; ++k) sockets.push_back(open_or_die());
  auto client = open_or_die();
  std::vector<unison::net::Transport*> all;
  for (auto& s : sockets) all.push_back(&s);
  EXPECT_FALSE(unison::net::wait_any(all, 2ms));
  ASSERT_TRUE(client.send(sockets[3].local_endpoint(), "(done)"));
  EXPECT_TRUE(unison::net::wait_any(all, 1s));
  EXPECT_FALSE(sockets[0].try_receive().has_value());
  auto got = sockets[3].try_receive();
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->data, "(done)");
  EXPECT_FALSE(unison::net::wait_any(all, 0us));
}

// ReadySet: the epoll set says which sockets are readable, keeps working from wait to wait, and is
// rebuilt when the list changes.
TEST(ReadySet, FlagsOnlyTheReadableSockets) {
  std::vector<UdpTransport> sockets;
  for (int k = 0; k < 6; ++k) sockets.push_back(open_or_die());
  auto client = open_or_die();
  std::vector<unison::net::Transport*> list;
  for (int k = 0; k < 5; ++k) list.push_back(&sockets[static_cast<std::size_t>(k)]);
  unison::net::ReadySet set;
  auto none = set.wait(list, 2ms);
  EXPECT_TRUE(set.selective());
  EXPECT_EQ(std::count(none.begin(), none.end(), 1), 0);
  ASSERT_TRUE(client.send(sockets[1].local_endpoint(), "(done)"));
  ASSERT_TRUE(client.send(sockets[4].local_endpoint(), "(done)"));
  for (int tries = 0; tries < 100; ++tries) {  // both datagrams may not be there at the first wake
    auto r = set.wait(list, 1s);
    if (r[1] && r[4]) break;
  }
  const auto flags = [&](std::chrono::microseconds timeout) {
    const auto f = set.wait(list, timeout);
    return std::vector<std::uint8_t>(f.begin(), f.end());
  };
  EXPECT_EQ(flags(0us), (std::vector<std::uint8_t>{0, 1, 0, 0, 1}));
  EXPECT_TRUE(sockets[1].try_receive().has_value());
  EXPECT_TRUE(sockets[4].try_receive().has_value());
  EXPECT_EQ(flags(0us), (std::vector<std::uint8_t>(5, 0)));
  // A longer list (a client connected): rebuilt, and the new socket is watched too.
  list.push_back(&sockets[5]);
  ASSERT_TRUE(client.send(sockets[5].local_endpoint(), "(init X)"));
  auto grown = set.wait(list, 1s);
  ASSERT_EQ(grown.size(), 6u);
  EXPECT_EQ(grown[5], 1);
  EXPECT_EQ(grown[0], 0);
}

// The server's sensor bursts: send_burst hands 150 datagrams to the kernel in sendmmsg chunks of
// 64; the receiver takes them with recvmmsg 8 at a time and hands them out one by one, in order,
// each with its sender, and has_queued() tells when datagrams already read are still held.
TEST(UdpTransport, BurstsKeepOrderAndSenders) {
  auto tx = open_or_die();
  auto tx2 = open_or_die();
  auto rx = open_or_die();
  std::vector<std::string> burst;
  for (int i = 0; i < 150; ++i) burst.push_back("(msg " + std::to_string(i) + ")" + std::string(1, '\0'));
  EXPECT_EQ(tx.send_burst(rx.local_endpoint(), burst), burst.size());
  EXPECT_EQ(tx.stats().sent, burst.size());
  EXPECT_EQ(tx.send_burst(rx.local_endpoint(), std::span<const std::string>{}), 0u);
  ASSERT_TRUE(tx2.send(rx.local_endpoint(), "(other)"));
  EXPECT_FALSE(rx.has_queued());  // nothing read from the socket yet
  std::size_t got = 0, held = 0;
  while (auto d = rx.receive(got < burst.size() ? 1000ms : 0ms)) {
    if (got < burst.size()) {
      ASSERT_EQ(d->data, burst[got]) << "datagram " << got;
      EXPECT_EQ(d->from, tx.local_endpoint());
    } else {
      EXPECT_EQ(d->data, "(other)");
      EXPECT_EQ(d->from, tx2.local_endpoint());  // the cached sender text follows a new sender
    }
    ++got;
    if (rx.has_queued()) ++held;
  }
  EXPECT_EQ(got, burst.size() + 1);
  EXPECT_GT(held, 100u);  // most were handed out from recvmmsg batches, not read one by one
  EXPECT_FALSE(rx.has_queued());
  EXPECT_EQ(rx.stats().received, burst.size() + 1);
  std::printf("[ burst ] %zu datagrams in order, %zu handed out from a batch already read\n", got, held);
  // An unresolvable destination fails the whole burst and counts every datagram.
  const std::vector<std::string> two{"a", "b"};
  EXPECT_EQ(tx.send_burst(Endpoint{"no.such.host.invalid", 1}, two), 0u);
  EXPECT_EQ(tx.stats().send_errors, 2u);
}
