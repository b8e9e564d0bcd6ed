// The suite's results as JUnit XML, as Jenkins and GitLab read it: <testsuites> with one
// <testsuite> per group, a <testcase> per case. Fail is a <failure>; InternalError and Timeout
// are an <error>; NotSupported is <skipped>; QualityWarning and Flake pass, with a line in
// <system-out> that says so. A case with a diff folder names its composite.png in <system-out>
// as [[ATTACHMENT|path]], the convention of Jenkins' JUnit attachments plugin.
#pragma once

#include <string>

#include "suite/suite_result.h"

namespace pipediff {

// out_dir: the run's --out folder, which the cases' folders are relative to; the attachments'
// paths are out_dir/folder/composite.png as out_dir is given (only folder/composite.png when
// it is empty). Text from the cases is escaped, and characters XML 1.0 does not allow (control
// characters, bytes that are not UTF-8) are written as \xHH.
std::string suite_junit_xml(const SuiteResult& result, const std::string& out_dir = "");

}  // namespace pipediff
