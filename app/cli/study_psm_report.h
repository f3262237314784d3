// Rows of the PSM convergence study (study_psm.h) as CSV, and the report made from them: K / K_ZH
// against N per option set, solid fraction and tau, the observed order of convergence, the spread
// over sphere positions, and the charts (docs/accuracy/psm_*.png).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "study_psm.h"

namespace bedlab::cli::study {

struct ConvergenceRow {
  std::string set;       // PsmSet::label()
  std::string position;  // "node", "between", "random"
  ArrayCase c;
  ArrayResult r;
};

std::string convergence_csv_header();
std::string convergence_csv_line(const ConvergenceRow& row);
// Rows of files written by `study convergence --csv` (repeated headers are skipped).
std::vector<ConvergenceRow> read_convergence_csv(const std::vector<std::string>& files);

// Observed order p of |K / K_ZH - 1| ~ C N^-p: least-squares slope of log|err| vs log N over the
// points with N >= n_min. Returns false with fewer than 2 points.
bool convergence_order(const std::vector<double>& N, const std::vector<double>& err, double& p, double& C);

// DIR/convergence.md (tables, orders, position spread) and DIR/psm_*.png; with `doc` also that
// Markdown file, its charts copied next to it.
void write_convergence_report(const std::vector<ConvergenceRow>& rows, const std::filesystem::path& dir,
                              const std::string& doc);

// `bedlab-cli study convergence ...` (study_convergence.cpp).
int cmd_study_convergence(const std::vector<std::string>& argv);

}  // namespace bedlab::cli::study
