#include "session/rule_docs.h"

#include <cctype>
#include <sstream>

namespace pipediff {
namespace {

// The lines of the section whose heading ("## " then the text) starts with `prefix`, up to the
// next heading of that level.
// A heading matches a rule's name alone ("faces") or followed by ':' ("falloff: ..."), and a
// section number followed by a space ("5.1 Proximity").
std::vector<std::string> section_lines(const char* text, const std::string& prefix,
                                       std::string* heading) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      if (inside) break;
      const std::string title = line.substr(3);
      inside = title.rfind(prefix, 0) == 0 || title + ":" == prefix;
      if (inside && heading) *heading = line.substr(3);
      continue;
    }
    if (inside) lines.push_back(line);
  }
  return lines;
}

// **bold** and `code` marks taken out: the terminal shows the words.
std::string plain(std::string text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "**") == 0) {
      ++i;
      continue;
    }
    if (text[i] != '`') out += text[i];
  }
  return out;
}

// GitHub's anchor for a heading: lower case, spaces to hyphens, other punctuation dropped.
std::string anchor(const std::string& heading) {
  std::string out;
  for (const char c : heading) {
    if (std::isalnum((unsigned char)c))
      out += char(std::tolower((unsigned char)c));
    else if (c == ' ' || c == '-')
      out += '-';
  }
  return out;
}

}  // namespace

std::vector<std::string> rule_paragraphs(std::string_view rule_name) {
  std::vector<std::string> paragraphs;
  std::string paragraph;
  auto finish = [&] {
    if (!paragraph.empty()) paragraphs.push_back(plain(paragraph));
    paragraph.clear();
  };
  for (const std::string& line :
       section_lines(pipelines_md, std::string(rule_name) + ":", nullptr)) {
    if (line.rfind("**Measured", 0) == 0) break;  // the Cornell box's figures: lesson has its own
    if (line.empty() || line.rfind("![", 0) == 0) {
      finish();
      continue;
    }
    paragraph += (paragraph.empty() ? "" : " ") + line;
  }
  finish();
  return paragraphs;
}

std::string rule_heading(std::string_view rule_name) {
  std::string heading;
  section_lines(pipelines_md, std::string(rule_name) + ":", &heading);
  return plain(heading);
}

std::string notes_heading(std::string_view section) {
  section = section.substr(0, section.find(','));  // "2.3, 3.4": the first
  std::string heading;
  section_lines(notes_md, std::string(section) + " ", &heading);
  return heading;
}

std::string notes_link(std::string_view section) {
  const std::string heading = notes_heading(section);
  return heading.empty() ? "docs/notes.md" : "docs/notes.md#" + anchor(heading);
}

}  // namespace pipediff
