// explain's method, for the command line and the window alike: from side A with the notes' rules
// against side B with GL's, switch A one rule at a time from the notes' value to GL's, in the
// rule table's order, and measure what each step changes. The steps telescope: the start's
// differing pixels plus every step's change are the final comparison's. Also each rule's effect
// alone, each rule's share whatever the order (its Shapley value), and a second view with both
// sides on the notes' values wherever B can follow them. Every comparison is exact (each
// differing pixel counts) and is measured three ways (measure.h): pixels, abs and max.
// The start, A on the notes' rules against B on GL's, is the baseline "the notes against GL".
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "compare/compare.h"
#include "pipeline/frame.h"
#include "pipeline/rules.h"
#include "scene/scene.h"
#include "session/measure.h"
#include "session/render_options.h"

namespace pipediff {

// One rule switched from its notes value to its gl value, on top of the steps before it.
struct ExplainStep {
  RuleId rule{};
  std::string setting;  // "near=clip": the rule at its gl value
  bool skipped = false;
  std::string skip_reason;  // "cpu-raster cannot follow it yet"; the rest is empty when skipped
  PipelineRules rules;      // what A drew this step with
  Frame a_frame;            // A after the step
  CompareResult after;      // a_frame against B
  CompareResult change;     // the previous A frame against this one
  Magnitudes change_in;     // after's magnitudes less the previous step's
};

// One rule alone, from the notes' values.
struct ExplainSolo {
  RuleId rule{};
  std::string setting;
  Magnitudes against_b;    // A with this rule alone, against B
  Magnitudes change_in;    // against_b less the start's
  bool changes_a = false;  // A's colours differ from the start's
};

// One rule's order-free share of the change from the start to the end: its Shapley value. The
// players are the steps' rules A drew; a set of them is worth its comparison with B, under each
// measure, with those rules at GL's values and the rest at the notes'. A rule's share is the change
// it makes when it joins the rules before it, averaged over the orders the rules can be switched
// in, so that the shares add up to the final figure less the start's in any case.
struct ExplainShare {
  RuleId rule{};
  std::string setting;
  std::array<double, all_measures.size()> change{};  // by measure

  double of(Measure measure) const { return change[std::size_t(measure)]; }
};

struct ExplainShares {
  std::vector<ExplainShare> rules;  // the steps' rules A drew, in table order
  // The rules that changed A's picture at their step or alone: the others, which changed no pixel
  // either way, are taken to change none anywhere (share 0). Confirmed when these rules together
  // draw the final picture's figure; otherwise every rule plays.
  std::vector<std::string> players;
  bool exact = false;    // averaged over every order of the players, through all their subsets
  long long orders = 0;  // the orders averaged: n! when exact, else those sampled
  int renders = 0;       // the subsets drawn for the shares alone
  // Up to this many players are shared exactly (2^n subsets); more are sampled.
  static constexpr int exact_limit = 8;
};

// Both sides on the notes' values, B as far as it can follow them.
struct ExplainNotesView {
  std::string b_rules;                  // describe_rules of what B drew
  std::vector<std::string> kept_rules;  // the rules B held at its own value (only A follows)
  CompareResult result;                 // A on the notes' rules against that B
};

struct ExplainResult {
  Frame b_frame;                   // B as prepared (GL's rules)
  Frame a_start_frame;             // A on the notes' rules
  CompareResult start;             // a_start_frame against B
  std::vector<ExplainStep> steps;  // every rule whose notes and gl values differ, in table order
  CompareResult final_result;      // the last step A drew against B (the start without one)
  Magnitudes sum_of_changes;       // of the steps A drew
  bool telescopes = false;         // start + sum_of_changes == final_result, every measure
  std::vector<ExplainSolo> solo;   // the rules A can follow, in table order
  ExplainShares shares;            // each step's rule, order-free
  ExplainNotesView notes_view;
  // Set when `cancel` stopped the work between two renders: the other fields are incomplete.
  bool cancelled = false;

  // A after the last step it drew: the picture final_result compares.
  const Frame& a_final_frame() const;
};

// Called before each render with the renders done so far and what comes next, and once more at
// the end with done == total ("done"). Runs on the thread that calls explain_rules.
using ExplainProgress = std::function<void(int done, int total, std::string_view what)>;

// `a` is the side whose rules are switched: its request is drawn with each step's rules (as far
// as its pipeline follows them) in place of its own. `b` is drawn as prepared, with GL's rules;
// the notes view draws it again with the notes preset fitted to its pipeline. `cancel`, when
// given, is read before each render; once it is true the result comes back with `cancelled`
// set. The scene's camera must not move while this runs. Throws what the renderers throw.
// `sampled_orders`: how many orders estimate the shares when more than ExplainShares::exact_limit
// rules play (in pairs, each order with its reverse; rounded up to even); 0: no shares at all.
// `exact_limit`: the most players shared exactly, over every order.
ExplainResult explain_rules(const Scene& scene, Renderers& renderers, const PreparedSide& a,
                            const PreparedSide& b, const ExplainProgress& progress = {},
                            const std::atomic<bool>* cancel = nullptr, int sampled_orders = 16,
                            int exact_limit = ExplainShares::exact_limit);

}  // namespace pipediff
