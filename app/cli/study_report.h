// Writers of `bedlab-cli study accuracy`: CSV table, Markdown table (with the Pareto front of
// each model marked), docs/accuracy-cost.md and the per-model error-vs-wall-time PNG charts.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "study_types.h"

namespace bedlab::cli::study {

void write_csv(const std::vector<Point>& pts, const Machine& m, const std::filesystem::path& file);
// The rows of a write_csv file (InputError naming --replot for a malformed one).
std::vector<Point> read_csv(const std::filesystem::path& file);
// One CSV line split into fields (RFC 4180 quotes: "" inside a quoted field is one ").
std::vector<std::string> split_csv_line(const std::string& line);
// Markdown body: one table per model, rows sorted by knob; '*' marks points on the Pareto front
// (no other point of the same model and error measure is both faster and more accurate).
std::string markdown_tables(const std::vector<Point>& pts);
std::string machine_markdown(const Machine& m, bool quick);
// The whole docs/accuracy-cost.md: how it was made, machine, tables, charts, GUI presets.
std::string accuracy_doc(const std::vector<Point>& pts, const Machine& m, bool quick,
                         const std::vector<std::string>& chart_files);
// One chart per model (log10 error vs log10 wall s, a series per error measure). Returns the
// files written (empty in a build without the headless renderer).
std::vector<std::string> write_charts(const std::vector<Point>& pts, const std::filesystem::path& dir);
bool on_pareto_front(const std::vector<Point>& pts, std::size_t i);

}  // namespace bedlab::cli::study
