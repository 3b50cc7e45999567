#include "unison/net/endpoint.hpp"

#include <netdb.h>
#include <sys/socket.h>

namespace unison::net {

std::string Endpoint::to_string() const {
  // IPv6 addresses contain ':' and are bracketed, as in URLs, so the port stays readable.
  if (address.find(':') != std::string::npos) return "[" + address + "]:" + std::to_string(port);
  return address + ":" + std::to_string(port);
}

Expected<std::string> resolve_host(const std::string& host) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  if (const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &res); rc != 0 || !res)
    return unexpected(std::string("cannot resolve host: ") + gai_strerror(rc), host);
  char buf[NI_MAXHOST];
  const int rc = getnameinfo(res->ai_addr, res->ai_addrlen, buf, sizeof buf, nullptr, 0, NI_NUMERICHOST);
  freeaddrinfo(res);
  if (rc != 0) return unexpected(std::string("cannot resolve host: ") + gai_strerror(rc), host);
  return std::string(buf);
}

}  // namespace unison::net
