#include "view/predict.h"

#include "base/error.h"

namespace pipediff {
namespace {

constexpr std::string_view cause_names[] = {"same", "coverage", "visibility", "shading"};
constexpr std::string_view brighter_names[] = {"a", "b", "same"};  // by Brighter
constexpr Brighter all_brighter[] = {Brighter::a, Brighter::b, Brighter::same};

// splitmix64: a round number spread over 64 bits, so that rounds 0, 1, 2 land far apart.
std::uint64_t spread(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

int channel_sum(Rgba8 c) { return c.r + c.g + c.b; }

// For each pixel that differs at the start, the first step (from 1) after which it matches B;
// 0 for the others.
std::vector<int> first_matching_step(const ExplainResult& result) {
  std::vector<int> first(result.start.error.size(), 0);
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const ExplainStep& step = result.steps[k];
    if (step.skipped) continue;
    for (std::size_t i = 0; i < first.size(); ++i) {
      if (first[i] == 0 && result.start.error[i] != 0 && step.after.error[i] == 0) {
        first[i] = int(k) + 1;
      }
    }
  }
  return first;
}

// The pixels a round may ask about: those that some step makes match, else every differing one.
std::vector<std::size_t> candidates(const ExplainResult& result, const std::vector<int>& first) {
  std::vector<std::size_t> matched, differing;
  for (std::size_t i = 0; i < first.size(); ++i) {
    if (first[i] != 0) matched.push_back(i);
    if (result.start.error[i] != 0) differing.push_back(i);
  }
  return matched.empty() ? differing : matched;
}

}  // namespace

std::string_view brighter_name(Brighter brighter) { return brighter_names[int(brighter)]; }

Brighter brighter_side(Rgba8 a, Rgba8 b) {
  const int sa = channel_sum(a), sb = channel_sum(b);
  return sa > sb ? Brighter::a : sb > sa ? Brighter::b : Brighter::same;
}

std::string_view cause_name(Cause cause) { return cause_names[int(cause)]; }

std::optional<PredictTruth> predict_truth(const ExplainResult& result, int round) {
  const std::vector<int> first = first_matching_step(result);
  const std::vector<std::size_t> pool = candidates(result, first);
  if (pool.empty()) return std::nullopt;
  const std::size_t i = pool[spread(std::uint64_t(round)) % pool.size()];
  const int width = result.start.width;
  PredictTruth truth;
  truth.pixel = {int(i % std::size_t(width)), int(i / std::size_t(width))};
  truth.a = result.a_start_frame.colour[i];
  truth.b = result.b_frame.colour[i];
  truth.brighter = brighter_side(truth.a, truth.b);
  truth.cause = result.start.cause_map.empty() ? Cause::none : result.start.cause_map[i];
  truth.step = first[i];
  if (truth.step == 0) {
    truth.rule = "none";
  } else {
    const ExplainStep& step = result.steps[std::size_t(truth.step) - 1];
    truth.rule = std::string(describe(step.rule).name);
    truth.setting = step.setting;
  }
  return truth;
}

void PredictGame::start(PredictTruth truth) {
  truth_ = std::move(truth);
  answers_ = {};
  revealed_ = false;
  ++rounds_;
}

void PredictGame::need_open(std::string_view what) const {
  if (!truth_) throw InputError(std::string(what) + ": no round: start one with 'predict'");
  if (revealed_) {
    throw InputError(std::string(what) + ": this round is revealed; 'predict' starts the next one");
  }
}

void PredictGame::answer_brighter(std::string_view word) {
  need_open("answer brighter");
  for (const Brighter b : all_brighter) {
    if (word == brighter_name(b)) {
      answers_.brighter = b;
      return;
    }
  }
  throw InputError("answer brighter: '" + std::string(word) + "': use a, b or same");
}

void PredictGame::answer_cause(std::string_view word) {
  need_open("answer cause");
  for (const Cause c : {Cause::coverage, Cause::visibility, Cause::shading}) {
    if (word == cause_name(c)) {
      answers_.cause = c;
      return;
    }
  }
  throw InputError("answer cause: '" + std::string(word) +
                   "': use coverage, visibility or shading");
}

void PredictGame::answer_rule(std::string_view word) {
  need_open("answer rule");
  const std::string_view name = word.substr(0, word.find('='));  // "near=clip" names near
  if (name == "none") {
    answers_.rule = "none";
    return;
  }
  std::string names;
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (name == rule.name) {
      answers_.rule = std::string(rule.name);
      return;
    }
    names += std::string(rule.name) + ", ";
  }
  throw InputError("answer rule: '" + std::string(word) + "' is not a rule; use " + names +
                   "or none");
}

void PredictGame::reveal() {
  need_open("reveal");
  revealed_ = true;
  score_ += int(brighter_right()) + int(cause_right()) + int(rule_right());
  asked_ += questions_per_round;
}

nlohmann::json PredictGame::json() const {
  if (!truth_) return {{"active", false}, {"score", score_}, {"asked", asked_}};
  const PredictTruth& t = *truth_;
  auto given = [](const auto& answer, auto name) {
    return answer ? nlohmann::json(std::string(name(*answer))) : nlohmann::json(nullptr);
  };
  auto same = [](auto x) { return x; };
  nlohmann::json j = {{"active", true},
                      {"round", rounds_},
                      {"pixel", {t.pixel.x, t.pixel.y}},
                      {"a_rgba", {t.a.r, t.a.g, t.a.b, t.a.a}},
                      {"answers",
                       {{"brighter", given(answers_.brighter, brighter_name)},
                        {"cause", given(answers_.cause, cause_name)},
                        {"rule", given(answers_.rule, same)}}},
                      {"revealed", revealed_},
                      {"score", score_},
                      {"asked", asked_}};
  if (!revealed_) return j;
  j["b_rgba"] = {t.b.r, t.b.g, t.b.b, t.b.a};
  j["correct"] = {{"brighter", brighter_name(t.brighter)},
                  {"cause", cause_name(t.cause)},
                  {"rule", t.rule},
                  {"setting", t.setting},
                  {"step", t.step}};
  j["right"] = {{"brighter", brighter_right()}, {"cause", cause_right()}, {"rule", rule_right()}};
  return j;
}

}  // namespace pipediff
