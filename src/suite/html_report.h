// The suite's summary as one self-contained HTML page (inline CSS and JavaScript, pictures as
// data: URIs, nothing fetched): the counts by outcome, and a table of every case that selects
// filter by outcome, group and baseline status, each case with a diff folder shown by a
// thumbnail of its composite.png that opens at full size when clicked, and a link to its
// report.html.
#pragma once

#include <string>

#include "suite/suite_result.h"

namespace pipediff {

// out_dir: the run's --out folder, which the cases' folders are relative to (composite.png is
// read from out_dir/folder/); html_dir: the folder the page is written into, which the links to
// each report.html are relative to. A composite.png that cannot be read is named in its cell.
std::string suite_html(const SuiteResult& result, const std::string& out_dir,
                       const std::string& html_dir);

}  // namespace pipediff
