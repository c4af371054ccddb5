#include "blocks/tables/lookup_1d.h"

#include "blocks/parameter_checks.h"
#include "blocks/tables/breakpoints.h"
#include "blocks/tables/csv_table.h"

namespace blocksim {
namespace {

const ParameterTable<Lookup1DSettings>& Table() {
  using S = Lookup1DSettings;
  static const ParameterTable<S> table(
      "Lookup1D",
      {Field("breakpoints", &S::breakpoints, "", "the inputs x_i, strictly increasing"),
       Field("table", &S::table, "", "the outputs y_i, one per breakpoint"),
       Field("file", &S::file, "",
             "a CSV file (from the folder of the diagram or model naming it) whose first two "
             "columns are x and y, instead of breakpoints and table")
           .Path(),
       Field("method", &S::method, "", "\"linear\" interpolation, or \"hold\" y_i up to x_(i+1)")
           .Rule(OneOf({"linear", "hold"})),
       Field("beyond", &S::beyond, "", "beyond the ends: \"clip\" or \"extrapolate\" (linear)")
           .Rule(OneOf(BeyondChoices()))});
  return table;
}

}  // namespace

Lookup1D::Lookup1D(const Lookup1DSettings& settings)
    : Block(Table().block_type()),
      x_(Table().Check(settings).breakpoints),
      y_(settings.table),
      hold_(settings.method == "hold"),
      extrapolate_(settings.beyond == "extrapolate") {
  const std::string source = settings.file.empty() ? "breakpoints" : "file";
  if (!settings.file.empty()) {
    x_.clear();
    y_.clear();
    const std::vector<CsvRow> rows = ReadCsvRows(type(), "file", settings.file);
    if (rows.front().values.size() < 2) FailParameter(type(), "file", "needs two columns, x and y");
    CheckColumnIncreases(type(), "file", settings.file, rows, 0);
    for (const CsvRow& row : rows) {
      x_.push_back(row.values[0]);
      y_.push_back(row.values[1]);
    }
  }
  CheckBreakpoints(type(), source, x_);
  if (settings.file.empty()) CheckSize(type(), "table", y_.size(), x_.size(), "one per breakpoint");
  u_ = DeclareInput("u");
  DeclareOutput("y", 1, "", Feedthrough::All());
  if (hold_) DeclareZeroCrossings(static_cast<int>(x_.size()) - 1);
}

BlockType Lookup1D::Describe() {
  return DescribeBlock<Lookup1D>(
      Table(), BlockCategory::kTables,
      "A function of one input given as a table (inline or a CSV file), interpolated or held.",
      "linear: y = y_i + (u - x_i) / (x_(i+1) - x_i) (y_(i+1) - y_i); hold: y = y_i for x_i <= u < "
      "x_(i+1); beyond the ends clipped or extrapolated");
}

void Lookup1D::CalcOutput(int, const Context& context, VectorRef output) const {
  if (hold_) {
    // The held segment: one past every breakpoint the input was at or above.
    int index = 0;
    for (int k = 1; k < static_cast<int>(x_.size()); ++k) index += context.mode(k - 1) >= 0;
    output[0] = y_[index];
    return;
  }
  const Bracket at = Locate(x_, context.input_value(u_), extrapolate_);
  output[0] = Interpolate(at, y_[at.index], y_[at.index + 1]);
}

void Lookup1D::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  if (!hold_) return;  // the linear table is continuous and declares none
  for (Eigen::Index k = 1; k < static_cast<Eigen::Index>(x_.size()); ++k) {
    functions[k - 1] = context.input_value(u_) - x_[k];
  }
}

}  // namespace blocksim
