#include "unison/test_support/fixture_trace.hpp"

#include <cstdlib>

#include <charconv>

#include "unison/logio/text_file.hpp"

namespace unison::test_support {

std::optional<PlayerId> client_player(std::string_view client) {
  if (client.size() < 2 || (client[0] != 'l' && client[0] != 'r')) return std::nullopt;
  int unum = 0;
  const auto r = std::from_chars(client.data() + 1, client.data() + client.size(), unum);
  if (r.ec != std::errc{} || r.ptr != client.data() + client.size() || unum < 1 || unum > 11)
    return std::nullopt;
  return PlayerId{client[0] == 'l' ? Side::Left : Side::Right, static_cast<Unum>(unum)};
}

std::vector<std::string> read_text_lines(const std::string& path) {
  std::vector<std::string> out;
  auto reader = logio::LineReader::open(path);
  if (!reader) return out;
  while (auto l = reader->next()) out.emplace_back(*l);
  return out;
}

std::string read_text(const std::string& path) {
  std::string out;
  for (const std::string& l : read_text_lines(path)) out.append(l).push_back('\n');
  return out;
}

Expected<std::vector<TraceLine>> read_fixture_trace(const std::string& path) {
  auto reader = logio::LineReader::open(path);
  if (!reader) return unexpected(reader.error());
  std::vector<TraceLine> out;
  while (auto l = reader->next()) {
    std::string_view s = *l;
    if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
    const int ln = static_cast<int>(reader->line_number());
    const auto where = [&] { return path + ":" + std::to_string(ln); };
    if (s.empty()) continue;
    TraceLine t;
    t.line = ln;
    if (s[0] == '#') {
      s.remove_prefix(s.size() > 1 && s[1] == ' ' ? 2 : 1);
      t.text = std::string(s);
      out.push_back(std::move(t));
      continue;
    }
    const bool from_server = s.starts_with("S> ");
    if (!from_server && !s.starts_with("C> ")) return unexpected("expected 'S> ', 'C> ' or '#'", where());
    s.remove_prefix(3);
    t.kind = from_server ? TraceLine::Kind::FromServer : TraceLine::Kind::FromClient;
    if (!from_server) {
      Cycle c = 0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), c);
      if (r.ec != std::errc{} || r.ptr == s.data() + s.size() || *r.ptr != ' ')
        return unexpected("expected a cycle number after 'C> '", where());
      t.cycle = c;
      s.remove_prefix(static_cast<std::size_t>(r.ptr - s.data()) + 1);
    }
    const std::size_t sp = s.find(' ');
    if (sp == std::string_view::npos || sp == 0)
      return unexpected("expected a client name and a datagram", where());
    t.client = std::string(s.substr(0, sp));
    t.text = std::string(s.substr(sp + 1));
    out.push_back(std::move(t));
  }
  if (reader->error()) return unexpected(*reader->error());
  return out;
}

std::string unescape_bytes(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      if (s[i + 1] == '\\') {
        out += '\\';
        ++i;
        continue;
      }
      if (s[i + 1] == 'n') {
        out += '\n';
        ++i;
        continue;
      }
      if (s[i + 1] == 'x' && i + 3 < s.size()) {
        out += static_cast<char>(std::stoi(std::string(s.substr(i + 2, 2)), nullptr, 16));
        i += 3;
        continue;
      }
    }
    out += s[i];
  }
  return out;
}

std::string transcript_field(const std::string& line, const std::string& key) {
  const auto p = line.find(key + "=");
  if (p == std::string::npos) return {};
  const auto e = line.find(' ', p);
  return line.substr(p + key.size() + 1, e - p - key.size() - 1);
}

int port_of(const std::string& addr) { return std::atoi(addr.substr(addr.rfind(':') + 1).c_str()); }

}  // namespace unison::test_support
