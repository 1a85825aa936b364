#pragma once
// The three tables of a report section, as text cells: trial counts per
// group, reference values beside the measured medians, metric summaries.
// Markdown and LaTeX render the same cells.
#include <string>

#include "analysis/report/report.hpp"
#include "analysis/text_table.hpp"

namespace sarbench {

std::string section_title(const ReportSection& rs);
TextTable counts_table(const ReportSection& rs);
TextTable references_table(const ReportSection& rs);
TextTable metrics_table(const ReportSection& rs);
// "thesis Table 6.4 (...)"; several sources joined by "; ".
std::string reference_sources(const ReportSection& rs);

inline constexpr const char* kMetricsNote =
    "Over the successful trials (status ok); quartiles by linear interpolation; 95 % CI: percentile bootstrap "
    "of the median (2000 resamples, seeded by the group).";
inline constexpr const char* kReferenceNote =
    "sarbench: median over the successful trials; deviation = (sarbench - reference) / reference.";

}  // namespace sarbench
