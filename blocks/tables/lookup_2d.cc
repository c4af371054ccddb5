#include "blocks/tables/lookup_2d.h"

#include "blocks/parameter_checks.h"
#include "blocks/tables/breakpoints.h"
#include "blocks/tables/csv_table.h"

namespace blocksim {
namespace {

const ParameterTable<Lookup2DSettings>& Table() {
  using S = Lookup2DSettings;
  static const ParameterTable<S> table(
      "Lookup2D",
      {Field("rows", &S::rows, "", "the breakpoints of u1, strictly increasing"),
       Field("columns", &S::columns, "", "the breakpoints of u2, strictly increasing"),
       Field("table", &S::table, "", "the outputs, row by row (one row per u1 breakpoint)"),
       Field("file", &S::file, "",
             "a CSV file (from the folder of the diagram or model naming it): column breakpoints "
             "after one ignored number in the first row, then a row breakpoint and its outputs per "
             "row")
           .Path(),
       Field("beyond", &S::beyond, "", "beyond the ends: \"clip\" or \"extrapolate\"")
           .Rule(OneOf(BeyondChoices()))});
  return table;
}

}  // namespace

Lookup2D::Lookup2D(const Lookup2DSettings& settings)
    : Block(Table().block_type()),
      rows_(Table().Check(settings).rows),
      columns_(settings.columns),
      table_(settings.table),
      extrapolate_(settings.beyond == "extrapolate") {
  const bool from_file = !settings.file.empty();
  if (from_file) {
    const std::vector<CsvRow> lines = ReadCsvRows(type(), "file", settings.file);
    if (lines.size() < 3 || lines.front().values.size() < 3) {
      FailParameter(type(), "file",
                    "needs a row of column breakpoints and at least two rows of the table, each "
                    "with at least two values after its breakpoint: '" +
                        settings.file + "'");
    }
    CheckRowIncreases(type(), "file", settings.file, lines.front(), 1);
    CheckColumnIncreases(type(), "file", settings.file, {lines.begin() + 1, lines.end()}, 0);
    const std::vector<double>& columns = lines.front().values;
    columns_.assign(columns.begin() + 1, columns.end());
    rows_.clear();
    table_.clear();
    for (size_t r = 1; r < lines.size(); ++r) {
      const std::vector<double>& row = lines[r].values;
      rows_.push_back(row[0]);
      table_.insert(table_.end(), row.begin() + 1, row.end());
    }
  }
  CheckBreakpoints(type(), from_file ? "file" : "rows", rows_);
  CheckBreakpoints(type(), from_file ? "file" : "columns", columns_);
  CheckSize(type(), "table", table_.size(), rows_.size() * columns_.size(),
            "len(rows) * len(columns)");
  u1_ = DeclareInput("u1");
  u2_ = DeclareInput("u2");
  DeclareOutput("y", 1, "", Feedthrough::All());
}

BlockType Lookup2D::Describe() {
  return DescribeBlock<Lookup2D>(
      Table(), BlockCategory::kTables,
      "A function of two inputs given as a table (inline or a CSV file), interpolated bilinearly.",
      "y = (1-a)(1-b) T(i,j) + a (1-b) T(i+1,j) + (1-a) b T(i,j+1) + a b T(i+1,j+1), a and b the "
      "fractions of u1 and u2 along their cells");
}

void Lookup2D::CalcOutput(int, const Context& context, VectorRef output) const {
  const Bracket r = Locate(rows_, context.input_value(u1_), extrapolate_);
  const Bracket c = Locate(columns_, context.input_value(u2_), extrapolate_);
  const double low = Interpolate(r, At(r.index, c.index), At(r.index + 1, c.index));
  const double high = Interpolate(r, At(r.index, c.index + 1), At(r.index + 1, c.index + 1));
  output[0] = Interpolate(c, low, high);
}

}  // namespace blocksim
