// TEST-ONLY reader of the golden physics traces (see golden_trace.hpp).

#include "golden_trace.hpp"

#include <zlib.h>

#include <cstdlib>
#include <memory>
#include <sstream>
#include <string_view>

namespace unison::golden {

namespace {

// A minimal s-expression tree: an atom or a list.
struct Node {
  std::string atom;  // empty for a list
  std::vector<Node> items;
  bool is_list = false;
  [[nodiscard]] bool is(std::string_view a) const { return !is_list && atom == a; }
  [[nodiscard]] double num() const { return std::strtod(atom.c_str(), nullptr); }
  [[nodiscard]] const Node* head() const { return is_list && !items.empty() ? &items[0] : nullptr; }
};

class Reader {
 public:
  explicit Reader(std::string_view s) : s_(s) {}
  // Parses every top-level expression of the string.
  Expected<std::vector<Node>> all() {
    std::vector<Node> out;
    skip();
    while (i_ < s_.size()) {
      auto n = one();
      if (!n) return unexpected(n.error());
      out.push_back(std::move(*n));
      skip();
    }
    return out;
  }

 private:
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
  }
  Expected<Node> one() {
    skip();
    if (i_ >= s_.size()) return unexpected("unexpected end at offset " + std::to_string(i_));
    Node n;
    if (s_[i_] == '(') {
      ++i_;
      n.is_list = true;
      for (;;) {
        skip();
        if (i_ >= s_.size()) return unexpected("missing ')' at offset " + std::to_string(i_));
        if (s_[i_] == ')') {
          ++i_;
          return n;
        }
        auto c = one();
        if (!c) return c;
        n.items.push_back(std::move(*c));
      }
    }
    if (s_[i_] == ')') return unexpected("unexpected ')' at offset " + std::to_string(i_));
    if (s_[i_] == '"') {
      const std::size_t j = s_.find('"', i_ + 1);
      if (j == std::string_view::npos) return unexpected("unterminated string at offset " + std::to_string(i_));
      n.atom = std::string(s_.substr(i_, j + 1 - i_));
      i_ = j + 1;
      return n;
    }
    const std::size_t b = i_;
    while (i_ < s_.size() && s_[i_] != ' ' && s_[i_] != '(' && s_[i_] != ')' && s_[i_] != '\t') ++i_;
    n.atom = std::string(s_.substr(b, i_ - b));
    return n;
  }
  std::string_view s_;
  std::size_t i_ = 0;
};

Expected<std::vector<std::string>> read_lines(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files too
  if (!f) return unexpected("cannot open " + path);
  std::string data;
  char buf[65536];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) data.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  std::vector<std::string> lines;
  std::istringstream in(data);
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

template <typename Params>
void assign_params(Params& p, const Node& msg) {
  for (std::size_t k = 1; k < msg.items.size(); ++k) {
    const Node& kv = msg.items[k];
    if (!kv.is_list || kv.items.size() != 2) continue;
    const std::string& name = kv.items[0].atom;
    const Node& v = kv.items[1];
    p.for_each([&](std::string_view n, auto& field) {
      if (n != name) return;
      using F = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<F, std::string>) {
        field = v.atom;
      } else if constexpr (std::is_same_v<F, bool>) {
        field = v.num() != 0.0;
      } else if constexpr (std::is_same_v<F, int>) {
        field = static_cast<int>(v.num());
      } else {
        field = v.num();
      }
    });
  }
}

Expected<FullState> fullstate_from(const Node& msg) {
  FullState fs;
  if (msg.items.size() < 2) return unexpected("short fullstate");
  fs.time = static_cast<int>(msg.items[1].num());
  for (std::size_t k = 2; k < msg.items.size(); ++k) {
    const Node& it = msg.items[k];
    const Node* h = it.head();
    if (!h) continue;
    if (h->is("pmode") && it.items.size() > 1) {
      fs.pmode = it.items[1].atom;
    } else if (h->is("count")) {
      for (std::size_t c = 1; c < it.items.size() && c <= fs.counts.size(); ++c)
        fs.counts[c - 1] = static_cast<int>(it.items[c].num());
    } else if (h->is_list && h->head() && h->head()->is("b")) {
      if (it.items.size() < 5) return unexpected("short ball in fullstate");
      fs.bx = it.items[1].num();
      fs.by = it.items[2].num();
      fs.bvx = it.items[3].num();
      fs.bvy = it.items[4].num();
    } else if (h->is_list && h->head() && h->head()->is("p")) {
      FsPlayer p;
      const Node& id = *h;
      if (id.items.size() < 4) return unexpected("short player id in fullstate");
      p.side = id.items[1].atom.empty() ? 'l' : id.items[1].atom[0];
      p.unum = static_cast<int>(id.items[2].num());
      std::size_t t = 3;
      if (id.items[t].is("g")) {
        p.goalie = true;
        ++t;
      }
      if (t < id.items.size()) p.type = static_cast<int>(id.items[t].num());
      std::vector<double> nums;
      for (std::size_t c = 1; c < it.items.size(); ++c) {
        const Node& e = it.items[c];
        if (!e.is_list) {
          if (nums.size() < 6) {
            nums.push_back(e.num());
          } else {
            p.flags.push_back(e.atom);
          }
        } else if (e.head() && e.head()->is("stamina") && e.items.size() >= 5) {
          p.stamina = e.items[1].num();
          p.effort = e.items[2].num();
          p.recovery = e.items[3].num();
          p.capacity = e.items[4].num();
        }
      }
      if (nums.size() < 6) return unexpected("short player in fullstate");
      p.x = nums[0];
      p.y = nums[1];
      p.vx = nums[2];
      p.vy = nums[3];
      p.body = nums[4];
      p.neck = nums[5];
      fs.players.push_back(std::move(p));
    }
  }
  return fs;
}

// One client command -> PlayerCmd (nullopt for commands the replay ignores: done, say, ...).
std::optional<PlayerCmd> player_cmd(const Node& c) {
  const Node* h = c.head();
  if (!h) return std::nullopt;
  const auto arg = [&](std::size_t i) { return i < c.items.size() ? c.items[i].num() : 0.0; };
  PlayerCmd pc;
  if (h->is("dash")) {
    Dash d;
    if (c.items.size() > 1 && c.items[1].is_list) {
      for (std::size_t i = 1; i < c.items.size(); ++i) {
        const Node& leg = c.items[i];
        if (!leg.head() || leg.items.size() < 3) continue;
        LegDash ld{leg.items[1].num(), leg.items[2].num()};
        if (leg.head()->is("l")) d.left = ld;
        if (leg.head()->is("r")) d.right = ld;
      }
    } else {
      d.power = arg(1);
      if (c.items.size() > 2) d.dir = arg(2);
    }
    pc.body = d;
  } else if (h->is("turn")) {
    pc.body = Turn{arg(1)};
  } else if (h->is("turn_neck")) {
    pc.neck = TurnNeck{arg(1)};
  } else if (h->is("kick")) {
    pc.body = Kick{arg(1), arg(2)};
  } else if (h->is("tackle")) {
    Tackle t{arg(1), std::nullopt};
    if (c.items.size() > 2) t.foul = c.items[2].is("on") || c.items[2].is("true");
    pc.body = t;
  } else if (h->is("catch")) {
    pc.body = Catch{arg(1)};
  } else if (h->is("move")) {
    pc.body = Move{arg(1), arg(2)};
  } else {
    return std::nullopt;
  }
  return pc;
}

}  // namespace

Expected<FullState> parse_fullstate(const std::string& msg) {
  Reader r(msg);
  auto nodes = r.all();
  if (!nodes) return unexpected(nodes.error());
  if (nodes->empty() || !nodes->front().head() || !nodes->front().head()->is("fullstate"))
    return unexpected("not a fullstate: " + msg.substr(0, 40));
  return fullstate_from(nodes->front());
}

Expected<Trace> read_trace(const std::string& path) {
  auto lines = read_lines(path);
  if (!lines) return unexpected(lines.error());
  Trace tr;
  const std::size_t slash = path.find_last_of('/');
  tr.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  tr.name = tr.name.substr(0, tr.name.find('.'));
  bool begun = false;
  bool params_done = false;
  bool type_done = false;
  std::vector<FullState> last_fs;  // of the latest time before BEGIN
  int last_fs_time = -1;
  for (std::size_t ln = 0; ln < lines->size(); ++ln) {
    const std::string& l = (*lines)[ln];
    const std::string where = path + ":" + std::to_string(ln + 1);
    if (l.rfind("# SERVER_CMD", 0) == 0) {
      tr.server_cmd = l;
      tr.referee = l.find("coach_w_referee=true") != std::string::npos;
      continue;
    }
    if (l.rfind("# BEGIN scenario", 0) == 0) {
      begun = true;
      tr.initial = last_fs;
      continue;
    }
    if (l.rfind("# END", 0) == 0) break;
    if (l.empty() || l[0] == '#') continue;
    const bool client_msg = l.rfind("C> ", 0) == 0;
    const bool server_msg = l.rfind("S> ", 0) == 0;
    if (!client_msg && !server_msg) continue;
    // "C> <cycle> <client> <datagram>" or "S> <client> <datagram>"
    std::size_t p = 3;
    if (client_msg) p = l.find(' ', p) + 1;
    const std::size_t q = l.find(' ', p);
    if (q == std::string::npos) continue;
    const std::string client = l.substr(p, q - p);
    const std::string text = l.substr(q + 1);

    if (server_msg) {
      if (!params_done && text.rfind("(server_param", 0) == 0) {
        Reader r(text);
        auto n = r.all();
        if (!n || n->empty()) return unexpected("bad server_param", where);
        assign_params(tr.sp, n->front());
        params_done = true;
      } else if (!type_done && text.rfind("(player_type (id 0)", 0) == 0) {
        Reader r(text);
        auto n = r.all();
        if (!n || n->empty()) return unexpected("bad player_type", where);
        assign_params(tr.type0, n->front());
        type_done = true;
      } else if (text.rfind("(fullstate", 0) == 0) {
        auto fs = parse_fullstate(text);
        if (!fs) return unexpected(fs.error().message, where);
        fs->line = static_cast<int>(ln + 1);
        if (!begun) {
          if (fs->time != last_fs_time) last_fs.clear();
          last_fs_time = fs->time;
          last_fs.push_back(*fs);
        } else {
          Event e;
          e.kind = Event::Kind::FullStateMsg;
          e.line = fs->line;
          e.client = client;
          e.fs = std::move(*fs);
          tr.events.push_back(std::move(e));
        }
      }
      continue;
    }
    if (!begun) continue;
    Reader r(text);
    auto nodes = r.all();
    if (!nodes) return unexpected(nodes.error().message, where);
    Event e;
    e.line = static_cast<int>(ln + 1);
    e.client = client;
    if (client == "t") {
      for (const Node& c : *nodes) {
        const Node* h = c.head();
        if (!h) continue;
        Event te = e;
        if (h->is("done")) {
          te.kind = Event::Kind::TrainerDone;
        } else if (h->is("change_mode") && c.items.size() > 1) {
          te.kind = Event::Kind::ChangeMode;
          te.mode = c.items[1].atom;
        } else if (h->is("move") && c.items.size() >= 4 && c.items[1].is_list) {
          const Node& obj = c.items[1];
          std::vector<double> a;
          for (std::size_t i = 2; i < c.items.size(); ++i) a.push_back(c.items[i].num());
          te.x = a[0];
          te.y = a[1];
          if (obj.head() && obj.head()->is("ball")) {
            te.kind = Event::Kind::MoveBall;
            if (a.size() >= 5) te.vel = std::array<double, 2>{a[3], a[4]};
          } else if (obj.head() && obj.head()->is("player") && obj.items.size() >= 3) {
            te.kind = Event::Kind::MovePlayer;
            te.team_side = obj.items[1].atom == "GoldR" ? 'r' : 'l';
            te.unum = static_cast<int>(obj.items[2].num());
            if (a.size() >= 3) te.angle_deg = a[2];
            if (a.size() >= 5) te.vel = std::array<double, 2>{a[3], a[4]};
          } else {
            continue;
          }
        } else {
          continue;  // eye/ear on/off, ...
        }
        tr.events.push_back(std::move(te));
      }
      continue;
    }
    e.kind = Event::Kind::PlayerDatagram;
    e.datagram = text;
    for (const Node& c : *nodes)
      if (auto pc = player_cmd(c)) e.cmds.push_back(*pc);
    tr.events.push_back(std::move(e));
  }
  if (!begun) return unexpected("no '# BEGIN scenario' line", path);
  if (!params_done) return unexpected("no (server_param ...)", path);
  if (tr.initial.empty()) return unexpected("no fullstate before the scenario", path);
  return tr;
}

}  // namespace unison::golden
