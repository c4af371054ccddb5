#include "apps/runs_csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "apps/csv_text.h"
#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/base/numbers.h"
#include "core/study/study_runs.h"

namespace blocksim {
namespace {

constexpr char kRunSeed[] = "run_seed";

// The columns that say which run a row is: its varied values, its seeds, its run seed.
std::vector<std::string> PointNames(const RunPoint& point) {
  std::vector<std::string> names;
  for (const auto& [name, value] : point.values) names.push_back(name);
  for (const auto& [name, seed] : point.seeds) names.push_back(name);
  if (point.run_seed) names.push_back(kRunSeed);
  return names;
}

std::vector<std::string> PointFields(const RunPoint& point) {
  std::vector<std::string> fields;
  for (const auto& [name, value] : point.values) fields.push_back(FormatNumber(value));
  for (const auto& [name, seed] : point.seeds) fields.push_back(std::to_string(seed));
  if (point.run_seed) fields.push_back(std::to_string(*point.run_seed));
  return fields;
}

std::vector<std::string> RowFields(const RunRecord& record) {
  std::vector<std::string> fields = {std::to_string(record.point.index),
                                     record.ok() ? "ok" : "failed"};
  const std::vector<std::string> point = PointFields(record.point);
  fields.insert(fields.end(), point.begin(), point.end());
  for (const auto& [name, value] : record.indices) {
    fields.push_back(record.ok() ? FormatNumber(value) : "nan");
  }
  fields.push_back(record.ok() ? "" : QuoteCsvField(record.error));
  return fields;
}

void WriteRow(std::ostream& out, const std::vector<std::string>& fields) {
  for (size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << fields[i];
  out << '\n';
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error({path}, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// One data row of runs.csv read back; `previous` is the index of the row before (or -1).
RunRecord ReadRow(const CsvRecord& row, const std::vector<std::string>& header,
                  const StudyDefinition& study, int run_count, int previous,
                  const std::string& path) {
  auto fail = [&](const std::string& message) {
    throw Error({path + ":" + std::to_string(row.line)}, message);
  };
  const std::vector<std::string>& fields = row.fields;
  if (fields.size() != header.size()) {
    fail("expected " + std::to_string(header.size()) + " fields, found " +
         std::to_string(fields.size()));
  }
  int index = -1;
  const std::string& index_text = fields[0];
  const auto parsed =
      std::from_chars(index_text.data(), index_text.data() + index_text.size(), index);
  if (parsed.ec != std::errc{} || parsed.ptr != index_text.data() + index_text.size() ||
      index < 0 || index >= run_count) {
    fail("'" + index_text + "' is not a run of the study (it has " + std::to_string(run_count) +
         ")");
  }
  if (index <= previous) {
    fail("run " + std::to_string(index) + " comes after run " + std::to_string(previous) +
         ": rows go up by index");
  }
  RunRecord record;
  record.point = StudyRun(study, index);
  const std::vector<std::string> point = PointFields(record.point);
  for (size_t i = 0; i < point.size(); ++i) {
    if (fields[2 + i] != point[i]) {
      fail("run " + index_text + " has " + header[2 + i] + " = " + fields[2 + i] +
           ", but the study gives it " + point[i]);
    }
  }
  const std::string& status = fields[1];
  if (status != "ok" && status != "failed") {
    fail("status '" + status + "' is neither ok nor failed");
  }
  record.error = fields.back();
  if ((status == "ok") != record.error.empty()) {
    fail("run " + index_text + " is " + status + (record.error.empty() ? " without" : " with") +
         " an error");
  }
  for (size_t i = 2 + point.size(); i + 1 < fields.size(); ++i) {
    const std::optional<double> value = ParseNumber(fields[i]);
    if (!value) fail("'" + fields[i] + "' is not a number (column '" + header[i] + "')");
    record.indices.emplace_back(header[i], *value);
  }
  return record;
}

}  // namespace

std::vector<std::string> RunsCsvHeader(const StudyDefinition& study,
                                       const std::vector<std::string>& index_names) {
  std::vector<std::string> header = {"index", "status"};
  const std::vector<std::string> point = PointNames(StudyRun(study, 0));
  header.insert(header.end(), point.begin(), point.end());
  header.insert(header.end(), index_names.begin(), index_names.end());
  header.push_back("error");
  return header;
}

void WriteRunsCsv(const std::string& path, const SweepResults& results) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    WriteRow(out, RunsCsvHeader(results.study, results.index_names));
    for (const RunRecord& record : results.records) WriteRow(out, RowFields(record));
  });
}

RunsCsv ReadRunsCsv(const std::string& path, const StudyDefinition& study) {
  const std::vector<CsvRecord> rows = ParseCsvRecords(ReadText(path), path);
  if (rows.empty()) throw Error({path}, "the file is empty (expected the header of runs.csv)");
  const std::vector<std::string>& header = rows.front().fields;
  const std::vector<std::string> fixed = RunsCsvHeader(study, {});
  const auto point_end = fixed.end() - 1;  // the columns before the indices
  if (header.size() < fixed.size() || !std::equal(fixed.begin(), point_end, header.begin()) ||
      header.back() != "error") {
    std::string expected;
    for (auto name = fixed.begin(); name != point_end; ++name) expected += *name + ",";
    throw Error({path + ":1"}, "expected the header of a runs.csv of this study: " + expected +
                                   " the performance indices, error");
  }
  RunsCsv table;
  table.index_names.assign(header.begin() + (point_end - fixed.begin()), header.end() - 1);
  const int run_count = RunCount(study);
  int previous = -1;
  for (size_t r = 1; r < rows.size(); ++r) {
    table.records.push_back(ReadRow(rows[r], header, study, run_count, previous, path));
    previous = table.records.back().point.index;
  }
  return table;
}

}  // namespace blocksim
