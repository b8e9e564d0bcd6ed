// What the docs say of a rule and of a section of the notes, quoted from docs/pipelines.md and
// docs/notes.md as they were when the binary was built (CMake embeds them), so that lesson can
// print the paragraph beside the pictures and a test can hold the two to each other.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pipediff {

extern const char* const pipelines_md;
extern const char* const notes_md;

// The paragraphs of the rule's section of docs/pipelines.md ("## falloff: ...") up to its
// measurements: what the notes do and what OpenGL does, markup removed. Empty when the section is
// missing.
std::vector<std::string> rule_paragraphs(std::string_view rule_name);
// The heading of the rule's section: "falloff: inverse square, or GL attenuation".
std::string rule_heading(std::string_view rule_name);

// The heading of a section of docs/notes.md ("5.1 Proximity"), empty when it has none, and the
// link to it ("docs/notes.md#51-proximity"). Of "2.3, 3.4", the first.
std::string notes_heading(std::string_view section);
std::string notes_link(std::string_view section);

}  // namespace pipediff
