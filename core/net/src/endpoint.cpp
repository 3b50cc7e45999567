#include "unison/net/endpoint.hpp"

namespace unison::net {

std::string Endpoint::to_string() const {
  // IPv6 addresses contain ':' and are bracketed, as in URLs, so the port stays readable.
  if (address.find(':') != std::string::npos) return "[" + address + "]:" + std::to_string(port);
  return address + ":" + std::to_string(port);
}

}  // namespace unison::net
