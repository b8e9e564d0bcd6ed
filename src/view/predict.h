// Predict mode, without a window: the window shows A at one pixel where A and B differ, hides B
// and the cause, and asks the student three things before it reveals them: which side is
// brighter there, why the pixel differs, and which rule makes it match. The pixel and its
// answers come from explain's result for the view (session/explain.h), so that every answer is
// one of explain's own figures:
//
//   the comparison  explain's start, "the notes against GL": A on the notes' rules against B on
//                   GL's, the pictures the window shows while a round is open;
//   the pixel       round k's is a seeded pick, the same every run: among the pixels that differ
//                   at the start and that some step makes match B, the one at
//                   splitmix64(k) mod their count in row-major order (all the differing pixels
//                   when no step makes any match);
//   brighter        the side whose r + g + b is larger at the pixel, or "same" when the sums are
//                   equal;
//   the cause       the start's cause at the pixel (coverage, visibility or shading);
//   the rule        the rule of the first step after which A's pixel matches B's (its error is
//                   0), in explain's order; "none" when no step makes it match.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

#include "compare/compare.h"
#include "session/explain.h"

namespace pipediff {

enum class Brighter { a, b, same };
std::string_view brighter_name(Brighter brighter);  // "a", "b", "same"
// The side with the larger r + g + b, or same.
Brighter brighter_side(Rgba8 a, Rgba8 b);

// What a round asks about, and its right answers.
struct PredictTruth {
  glm::ivec2 pixel{0};
  Rgba8 a, b;  // the start's A and B at the pixel
  Brighter brighter = Brighter::same;
  Cause cause = Cause::none;
  std::string rule;     // "coverage": a rule's name; "none" when no step makes the pixel match
  std::string setting;  // "coverage=pixel-centre": the step's setting; empty with "none"
  int step = 0;         // that step, from 1; 0 with "none"
};

// Round `round`'s pixel and answers; nullopt when nothing differs at the start.
std::optional<PredictTruth> predict_truth(const ExplainResult& result, int round);

struct PredictAnswers {
  std::optional<Brighter> brighter;
  std::optional<Cause> cause;
  std::optional<std::string> rule;  // a rule's name, or "none"
};

// Rounds, one at a time, and the score over those revealed: one point per right answer, three
// questions a round (an unanswered question counts as wrong).
class PredictGame {
 public:
  static constexpr int questions_per_round = 3;

  // A new round on `truth`: the answers so far and the reveal are forgotten, the score kept.
  void start(PredictTruth truth);
  // The round is dropped unrevealed and unscored (the view it was asked in has gone).
  void abandon() { truth_.reset(); }

  // Throw InputError, naming what is accepted, for a word that is not an answer or when no
  // round is open. `rule` takes a rule's name, a setting ("near=clip") or "none".
  void answer_brighter(std::string_view word);
  void answer_cause(std::string_view word);
  void answer_rule(std::string_view word);
  // Shows the right answers and scores the round; throws InputError when no round is open.
  void reveal();

  bool active() const { return truth_.has_value(); }              // a round exists
  bool open() const { return truth_.has_value() && !revealed_; }  // it waits for the reveal
  bool revealed() const { return revealed_; }
  int rounds() const { return rounds_; }  // started, this one included
  int score() const { return score_; }
  int asked() const { return asked_; }  // questions in the revealed rounds
  const PredictTruth& truth() const { return *truth_; }
  const PredictAnswers& answers() const { return answers_; }

  bool brighter_right() const { return answers_.brighter == truth_->brighter; }
  bool cause_right() const { return answers_.cause == truth_->cause; }
  bool rule_right() const { return answers_.rule == truth_->rule; }

  // The round as the window's `inspect` writes it: the pixel, A's colour, the answers given,
  // whether it is revealed, the score; the right answers (and B's colour) once revealed.
  nlohmann::json json() const;

 private:
  void need_open(std::string_view what) const;

  std::optional<PredictTruth> truth_;
  PredictAnswers answers_;
  bool revealed_ = false;
  int rounds_ = 0, score_ = 0, asked_ = 0;
};

// The names of the causes a differing pixel can have, as the window and `answer cause` say them.
std::string_view cause_name(Cause cause);  // "same", "coverage", "visibility", "shading"

}  // namespace pipediff
