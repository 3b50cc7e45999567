#include "unison/server/net/admission.hpp"

#include <string>

#include "unison/protocol/sexpr.hpp"

namespace unison::server {

bool is_binary(std::string_view s) {
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x7f) return true;
    if (u < 0x20 && u != '\t' && u != '\n' && u != '\r') return true;
  }
  return false;
}

std::optional<AdmittedDatagram> admit_datagram(const net::Datagram& d, std::size_t max_bytes,
                                               ServerStats& stats) {
  if (d.data.size() > max_bytes) {
    ++stats.dropped_oversized;
    return std::nullopt;
  }
  AdmittedDatagram a;
  a.nul_terminated = d.data.find('\0') != std::string::npos;
  a.text = protocol::truncate_at_nul(d.data);
  if (is_binary(a.text)) {
    ++stats.dropped_binary;
    return std::nullopt;
  }
  return a;
}

void send_message(net::Transport& socket, const net::Endpoint& to, std::string_view text) {
  std::string buf;
  buf.reserve(text.size() + 1);
  buf.append(text);
  buf.push_back('\0');
  (void)socket.send(to, buf);
}

}  // namespace unison::server
