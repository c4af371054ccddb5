#include "blocks/sources/from_file.h"

#include "blocks/tables/csv_table.h"

namespace blocksim {
namespace {

const ParameterTable<FromFileSettings>& Table() {
  using S = FromFileSettings;
  static const ParameterTable<S> table(
      "FromFile",
      {Field("file", &S::file, "",
             "the CSV file (from the folder of the diagram or model naming it): time, then one "
             "column per element of y")
           .Rule({{}, [](const std::string& v) { return !v.empty(); }, "must be a file name"})
           .Required()
           .Path(),
       Field("method", &S::method, "", "\"linear\" between the rows, or \"hold\"")
           .Rule(OneOf({"linear", "hold"}))});
  return table;
}

}  // namespace

FromFile::FromFile(const FromFileSettings& settings)
    : TimeTableSource(Table().block_type(), Table().Check(settings).method == "hold") {
  std::vector<double> times;
  std::vector<double> values;
  const std::vector<CsvRow> rows = ReadCsvRows(type(), "file", settings.file);
  const int width = static_cast<int>(rows.front().values.size()) - 1;
  if (width < 1) {
    FailParameter(type(), "file",
                  "needs a time column and at least one value column: '" + settings.file + "'");
  }
  CheckColumnIncreases(type(), "file", settings.file, rows, 0);
  for (const CsvRow& row : rows) {
    times.push_back(row.values[0]);
    values.insert(values.end(), row.values.begin() + 1, row.values.end());
  }
  SetTable(std::move(times), std::move(values), width, "file", "file");
}

BlockType FromFile::Describe() {
  return DescribeBlock<FromFile>(
      Table(), BlockCategory::kSources,
      "A source read from a CSV time series (time, then one column per element), linear or held.",
      "y = the file's row at t, interpolated linearly between rows or held; the end rows beyond "
      "the ends",
      {{"file", std::string("diagrams/examples/speed_profile.csv")}});
}

}  // namespace blocksim
