// MemoryNetwork: deterministic in-process datagrams with UDP's semantics.
#include "unison/net/memory_transport.hpp"

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

using namespace std::chrono_literals;
using unison::net::Endpoint;
using unison::net::MemoryNetwork;

TEST(MemoryTransport, DeliversInOrderWithSender) {
  MemoryNetwork net;
  auto server = std::move(net.open("127.0.0.1", 6000)).value();
  auto c1 = std::move(net.open()).value();
  auto c2 = std::move(net.open()).value();
  EXPECT_EQ(c1->local_endpoint(), (Endpoint{"127.0.0.1", 32768}));  // deterministic ports
  EXPECT_EQ(c2->local_endpoint(), (Endpoint{"127.0.0.1", 32769}));
  ASSERT_TRUE(c1->send(server->local_endpoint(), "a"));
  ASSERT_TRUE(c2->send(server->local_endpoint(), "b"));
  ASSERT_TRUE(c1->send(server->local_endpoint(), "c"));
  EXPECT_EQ(server->pending(), 3u);
  EXPECT_EQ(net.pending(), 3u);
  auto d1 = server->try_receive();
  auto d2 = server->try_receive();
  auto d3 = server->try_receive();
  ASSERT_TRUE(d1 && d2 && d3);
  EXPECT_EQ(d1->data + d2->data + d3->data, "abc");
  EXPECT_EQ(d1->from, c1->local_endpoint());
  EXPECT_EQ(d2->from, c2->local_endpoint());
  EXPECT_FALSE(server->try_receive().has_value());
  EXPECT_EQ(server->stats().received, 3u);
}

// Transport::send_burst's default: one send() per datagram, in order; a burst to nobody is lost
// like UDP (handed over, each datagram counted as a send error).
TEST(MemoryTransport, BurstIsOneSendEach) {
  MemoryNetwork net;
  auto server = std::move(net.open("127.0.0.1", 6000)).value();
  auto c = std::move(net.open()).value();
  const std::vector<std::string> burst{"(sense_body 1)", "(see 1)", "(think)"};
  EXPECT_EQ(server->send_burst(c->local_endpoint(), burst), 3u);
  std::string got;
  while (auto d = c->try_receive()) got += d->data;
  EXPECT_EQ(got, "(sense_body 1)(see 1)(think)");
  EXPECT_EQ(server->send_burst(Endpoint{"127.0.0.1", 1}, burst), 3u);
  EXPECT_EQ(server->stats().sent, 3u);
  EXPECT_EQ(server->stats().send_errors, 3u);
}

TEST(MemoryTransport, ReplyPortAndDrops) {
  MemoryNetwork net;
  auto a = std::move(net.open("127.0.0.1", 6000)).value();
  auto client = std::move(net.open()).value();
  ASSERT_TRUE(client->send(a->local_endpoint(), "(init T)"));
  auto init = a->try_receive();
  ASSERT_TRUE(init);
  auto b = std::move(net.open()).value();
  ASSERT_TRUE(b->send(init->from, "(init l 1 before_kick_off)"));
  auto reply = client->try_receive();
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->from, b->local_endpoint());
  // Bound twice: an error that names the endpoint.
  auto again = net.open("127.0.0.1", 6000);
  ASSERT_FALSE(again.has_value());
  EXPECT_EQ(again.error().message, "127.0.0.1:6000 is already bound");
  // Nobody at the destination: dropped, as UDP would.
  ASSERT_TRUE(client->send(Endpoint{"127.0.0.1", 1}, "lost"));
  EXPECT_EQ(net.dropped(), 1u);
  EXPECT_EQ(client->stats().send_errors, 1u);
  // After a transport is destroyed its endpoint is free and datagrams to it are dropped.
  const Endpoint b_ep = b->local_endpoint();
  b.reset();
  ASSERT_TRUE(client->send(b_ep, "late"));
  EXPECT_EQ(net.dropped(), 2u);
}

TEST(MemoryTransport, TimeoutAndCrossThreadWakeup) {
  MemoryNetwork net;
  auto rx = std::move(net.open()).value();
  auto tx = std::move(net.open()).value();
  EXPECT_FALSE(rx->receive(10ms).has_value());
  std::thread sender([&] {
    std::this_thread::sleep_for(20ms);
    (void)tx->send(rx->local_endpoint(), "wake");
  });
  auto got = rx->receive(5000ms);
  sender.join();
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->data, "wake");
}

TEST(MemoryTransport, TruncatesLikeASmallBuffer) {
  MemoryNetwork net(8192);
  auto rx = std::move(net.open()).value();
  auto tx = std::move(net.open()).value();
  std::string big(10000, '\0');
  big[9999] = 'z';
  ASSERT_TRUE(tx->send(rx->local_endpoint(), big));
  auto got = rx->try_receive();
  ASSERT_TRUE(got);
  EXPECT_TRUE(got->truncated);
  EXPECT_EQ(got->data.size(), 8192u);
  EXPECT_EQ(rx->stats().truncated, 1u);
}

TEST(MemoryTransport, NetworkMayDieFirst) {
  std::unique_ptr<unison::net::MemoryTransport> t;
  {
    MemoryNetwork net;
    t = std::move(net.open()).value();
  }
  ASSERT_TRUE(t->send(t->local_endpoint(), "self"));
  auto got = t->try_receive();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->data, "self");
}

TEST(MemoryTransport, WaitAnySeesQueuedDatagrams) {
  MemoryNetwork net;
  auto a = std::move(net.open("127.0.0.1", 6000)).value();
  auto b = std::move(net.open()).value();
  std::vector<unison::net::Transport*> both{a.get(), b.get()};
  EXPECT_FALSE(unison::net::wait_any(both, 1ms));
  ASSERT_TRUE(b->send(a->local_endpoint(), "x"));
  EXPECT_TRUE(unison::net::wait_any(both, 0us));
}
