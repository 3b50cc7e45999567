#include "unison/net/transport.hpp"

namespace unison::net {

std::size_t Transport::send_burst(const Endpoint& to, std::span<const std::string> datagrams) {
  std::size_t sent = 0;
  for (const std::string& d : datagrams)
    if (send(to, d)) ++sent;  // a failure is counted by send(); the rest still go out
  return sent;
}

}  // namespace unison::net
