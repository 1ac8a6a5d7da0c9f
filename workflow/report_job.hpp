#pragma once
// `rootdem report` as a function: checks, ensembles, measurements, the penetrometer study,
// figures, report.json and report.html. Returns what the report says as a whole; the command
// exits with exit_status(verdict) (0 passed, 1 a check failed, 5 inconclusive or nothing evaluated).
#include "workflow/report_checks.hpp"
#include "workflow/report_options.hpp"
#include <string>

namespace rootdem::workflow {

struct ReportOutcome {
  ReportVerdict verdict = ReportVerdict::nothing_evaluated;
  std::string summary;  // CheckList::summary_line()
};
ReportOutcome run_report(ReportOptions options);

}  // namespace rootdem::workflow
