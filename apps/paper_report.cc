#include "apps/paper_report.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/csv_reader.h"
#include "core/base/errors.h"

namespace blocksim {
namespace {

using Json = nlohmann::json;

Json ReadJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error({path}, "cannot read file");
  try {
    return Json::parse(in);
  } catch (const Json::parse_error& error) {
    throw Error({path}, std::string("not valid JSON: ") + error.what());
  }
}

// Four significant digits, as the paper mostly reports.
std::string Format(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}

// One diagram's results, read once.
struct RunResults {
  Json metrics;
  CsvTable signals;
};

class Report {
 public:
  Report(std::string values_path, std::string output_directory)
      : values_path_(std::move(values_path)), directory_(std::move(output_directory)) {}

  std::string Write() {
    const Json values = ReadJson(values_path_);
    out_ << "# " << values.value("title", "Reproduction report") << "\n\n";
    out_ << "Each row: the paper's value, blocksim's, and the relative difference "
            "(blocksim - paper) / |paper|. Signal extremes come from the logged signals "
            "(signals.csv), indices from metrics.json.\n";
    for (const Json& section : values.at("sections")) WriteSection(section);
    WriteRunFacts();
    return out_.str();
  }

 private:
  void WriteSection(const Json& section) {
    out_ << "\n## " << section.at("heading").get<std::string>() << "\n\n";
    if (section.contains("note")) out_ << section["note"].get<std::string>() << "\n\n";
    out_ << "| quantity | run | paper | blocksim | difference |\n|---|---|---|---|---|\n";
    for (const Json& row : section.at("rows")) {
      const std::string diagram = row.at("diagram");
      const double ours = Measure(row);
      out_ << "| " << row.at("quantity").get<std::string>() << " | " << diagram << " | ";
      const Json& paper = row.contains("paper") ? row["paper"] : Json();
      if (paper.is_number()) {
        const double value = paper.get<double>();
        out_ << Format(value) << " | " << Format(ours) << " | "
             << Format(100 * (ours - value) / std::abs(value)) << " % |\n";
      } else {
        out_ << (paper.is_string() ? paper.get<std::string>() : "not reported") << " | "
             << Format(ours) << " | |\n";
      }
    }
  }

  double Measure(const Json& row) {
    const std::string where = values_path_ + ": '" + row.at("quantity").get<std::string>() + "'";
    const RunResults& run = Results(row.at("diagram"));
    if (row.contains("index")) {
      const std::string index = row["index"];
      const Json& indices = run.metrics.at("indices");
      if (!indices.contains(index)) {
        throw Error({where}, "no index '" + index + "' in the metrics of " +
                                 row.at("diagram").get<std::string>());
      }
      return indices[index].get<double>();
    }
    const std::string signal = row.at("signal");
    const int column = run.signals.FindColumn(signal);
    if (column < 0) {
      throw Error({where},
                  "no logged signal '" + signal + "' in " + row.at("diagram").get<std::string>());
    }
    const double from = row.value("from", -INFINITY), to = row.value("to", INFINITY);
    const std::string stat = row.at("stat");
    if (stat != "min" && stat != "max") throw Error({where}, "stat must be min or max");
    const std::vector<double>& times = run.signals.columns[run.signals.FindColumn("time")];
    const std::vector<double>& values = run.signals.columns[column];
    double extreme = stat == "min" ? INFINITY : -INFINITY;
    for (size_t i = 0; i < values.size(); ++i) {
      if (times[i] < from || times[i] > to) continue;
      extreme = stat == "min" ? std::min(extreme, values[i]) : std::max(extreme, values[i]);
    }
    return extreme;
  }

  const RunResults& Results(const std::string& diagram) {
    auto it = runs_.find(diagram);
    if (it != runs_.end()) return it->second;
    const std::string base = directory_ + "/" + diagram + "/";
    RunResults results{ReadJson(base + "metrics.json"), ReadCsv(base + "signals.csv")};
    return runs_.emplace(diagram, std::move(results)).first->second;
  }

  void WriteRunFacts() {
    out_ << "\n## Runs\n\n| run | solver | step | steps | events | wall time |\n"
            "|---|---|---|---|---|---|\n";
    for (const auto& [diagram, run] : runs_) {
      const Json& facts = run.metrics.at("run");
      out_ << "| " << diagram << " | " << facts.at("solver").get<std::string>() << " | "
           << Format(facts.at("step").get<double>()) << " | " << facts.at("steps") << " | "
           << facts.at("events") << " | " << Format(facts.at("wall_seconds").get<double>())
           << " s |\n";
    }
  }

  std::string values_path_;
  std::string directory_;
  std::map<std::string, RunResults> runs_;
  std::ostringstream out_;
};

}  // namespace

std::string PaperReport(const std::string& values_path, const std::string& output_directory) {
  try {
    return Report(values_path, output_directory).Write();
  } catch (const Json::exception& error) {
    throw Error({values_path}, std::string("unexpected shape: ") + error.what());
  }
}

}  // namespace blocksim
