#include "unison/worldmodel/say_codec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace unison {
namespace {

constexpr std::string_view kAlphabet =
    "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ-.+*/?<>_";
constexpr std::uint64_t kBase = kAlphabet.size();  // 71

// Position grid: x in [-57.6, 57.6], y in [-39.2, 39.2] at 0.2 m (the pitch plus its margin).
constexpr double kPosStep = 0.2;
constexpr std::uint64_t kNx = 577, kNy = 393;
constexpr double kXMin = -57.6, kYMin = -39.2;
// Velocity grid: [-3, 3] at 0.1 m/cycle (ball_speed_max 3).
constexpr double kVelStep = 0.1;
constexpr std::uint64_t kNv = 61;
constexpr double kVMin = -3.0;
// The intent character's codes (say_codec.hpp): 0..kSayIntentMaxCost handling at that cost,
// kPassCodeBase + unum passing to that teammate, kNoIntentCode not handling the ball.
constexpr std::uint64_t kPassCodeBase = kSayIntentMaxCost;
constexpr std::uint64_t kNoIntentCode = kPassCodeBase + kMaxPlayers + 1;  // 70, the alphabet's last
static_assert(kNoIntentCode == kBase - 1);

std::uint64_t quant(double v, double lo, double step, std::uint64_t n) {
  const double k = std::round((v - lo) / step);
  return static_cast<std::uint64_t>(std::clamp(k, 0.0, static_cast<double>(n - 1)));
}
double dequant(std::uint64_t k, double lo, double step) { return lo + static_cast<double>(k) * step; }

std::string to_base(std::uint64_t v, int digits) {
  std::string s(static_cast<std::size_t>(digits), '0');
  for (int i = digits - 1; i >= 0; --i) {
    s[static_cast<std::size_t>(i)] = kAlphabet[v % kBase];
    v /= kBase;
  }
  return s;
}
std::optional<std::uint64_t> from_base(std::string_view s) {
  std::uint64_t v = 0;
  for (char c : s) {
    const auto p = kAlphabet.find(c);
    if (p == std::string_view::npos) return std::nullopt;
    v = v * kBase + p;
  }
  return v;
}

std::uint64_t pack_pos(const Vec2& p) {
  return quant(p.x, kXMin, kPosStep, kNx) * kNy + quant(p.y, kYMin, kPosStep, kNy);
}
Vec2 unpack_pos(std::uint64_t k) {
  return {dequant(k / kNy, kXMin, kPosStep), dequant(k % kNy, kYMin, kPosStep)};
}

char intent_char(const SayIntent& i) {
  std::uint64_t k = kNoIntentCode;
  if (i.pass_to && *i.pass_to >= 1 && *i.pass_to <= kMaxPlayers) {
    k = kPassCodeBase + static_cast<std::uint64_t>(*i.pass_to);
  } else if (i.handling) {
    k = static_cast<std::uint64_t>(std::clamp(i.cost, 0, kSayIntentMaxCost));
  }
  return kAlphabet[k];
}
std::optional<SayIntent> intent_of(char c) {
  const auto k = kAlphabet.find(c);
  if (k == std::string_view::npos) return std::nullopt;
  SayIntent i;
  if (k <= static_cast<std::size_t>(kSayIntentMaxCost)) {
    i.handling = true;
    i.cost = static_cast<int>(k);
  } else if (k < kNoIntentCode) {
    i.handling = true;
    i.pass_to = static_cast<Unum>(k - kPassCodeBase);
  }
  return i;
}

}  // namespace

std::string encode_say(const TeamSay& say) {
  const std::uint64_t self = pack_pos(say.sender_pos);
  const std::string tail = say.intent ? std::string(1, intent_char(*say.intent)) : std::string();
  if (!say.ball) return (say.stuck ? "V" : "v") + to_base(self, 3) + tail;
  const Vec2 v = say.ball_vel.value_or(Vec2{});
  const std::uint64_t vel = quant(v.x, kVMin, kVelStep, kNv) * kNv + quant(v.y, kVMin, kVelStep, kNv);
  // ball (577*393) * vel (61*61) * self (577*393) = 1.9e14 < 71^8 = 6.5e14.
  const std::uint64_t n = (pack_pos(*say.ball) * (kNv * kNv) + vel) * (kNx * kNy) + self;
  const bool handoff = say.handoff && say.intent && say.intent->pass_to;
  return (handoff ? (say.stuck ? "H" : "h") : (say.stuck ? "U" : "u")) + to_base(n, 8) + tail;
}

std::optional<TeamSay> decode_say(std::string_view text) {
  if ((text.size() == 4 || text.size() == 5) && (text[0] == 'v' || text[0] == 'V')) {
    const auto n = from_base(text.substr(1, 3));
    if (!n || *n >= kNx * kNy) return std::nullopt;
    TeamSay s{unpack_pos(*n), std::nullopt, std::nullopt, text[0] == 'V'};
    if (text.size() == 5) {
      s.intent = intent_of(text[4]);
      if (!s.intent) return std::nullopt;
    }
    return s;
  }
  const bool handoff = !text.empty() && (text[0] == 'h' || text[0] == 'H');
  if ((text.size() == 9 || text.size() == 10) && (text[0] == 'u' || text[0] == 'U' || handoff)) {
    const auto n = from_base(text.substr(1, 8));
    if (!n) return std::nullopt;
    const std::uint64_t self = *n % (kNx * kNy);
    const std::uint64_t rest = *n / (kNx * kNy);
    const std::uint64_t vel = rest % (kNv * kNv);
    const std::uint64_t ball = rest / (kNv * kNv);
    if (ball >= kNx * kNy) return std::nullopt;
    TeamSay s;
    s.sender_pos = unpack_pos(self);
    s.ball = unpack_pos(ball);
    s.ball_vel = Vec2{dequant(vel / kNv, kVMin, kVelStep), dequant(vel % kNv, kVMin, kVelStep)};
    s.stuck = text[0] == 'U' || text[0] == 'H';
    if (text.size() == 10) {
      s.intent = intent_of(text[9]);
      if (!s.intent) return std::nullopt;
    }
    if (handoff && !(s.intent && s.intent->pass_to)) return std::nullopt;
    s.handoff = handoff;
    return s;
  }
  return std::nullopt;
}

}  // namespace unison
