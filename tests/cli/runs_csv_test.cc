// runs.csv read back: every record as it was written, bit for bit, whatever its error text
// holds; and a file that is not a runs.csv of the study is refused at its line.

#include "apps/runs_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "apps/csv_text.h"
#include "core/base/errors.h"
#include "core/base/numbers.h"
#include "core/study/study_runs.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

// Two sampled values, seed replicates of the run seed: 3 x 2 = 6 runs.
StudyDefinition Study() {
  StudyDefinition study;
  study.name = "s";
  study.seed = 5;
  study.samples =
      Samples{3,
              SampleMethod::kRandom,
              {{"a", UniformDistribution{0, 1}}, {"b", NormalDistribution{1e-7, 3e-9, {}}}}};
  study.seeds = Seeds{2, {}};
  return study;
}

SweepResults Results() {
  SweepResults results;
  results.study = Study();
  results.range = {0, 6};
  results.index_names = {"ctrl/itae", "isu"};
  for (const int k : {0, 2, 3, 5}) {
    RunRecord record;
    record.point = StudyRun(results.study, k);
    record.indices = {{"ctrl/itae", 1.0 / (k + 3)}, {"isu", std::sqrt(k + 2.0) * 1e300}};
    results.records.push_back(record);
  }
  results.records[1].error = "d.xml:3:5: error: \"x\", said the block,\nthen stopped";
  for (auto& [name, value] : results.records[1].indices) {
    value = std::numeric_limits<double>::quiet_NaN();
  }
  return results;
}

TEST(RunsCsv, RecordsReadBackAsWritten) {
  test_support::ScratchDir dir;
  const SweepResults written = Results();
  WriteRunsCsv(dir.path() + "/runs.csv", written);
  const std::string text = test_support::ReadFile(dir.path() + "/runs.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), "index,status,a,b,run_seed,ctrl/itae,isu,error");
  EXPECT_NE(text.find(",nan,nan,\"d.xml:3:5: error: \"\"x\"\", said the block,\nthen stopped\"\n"),
            std::string::npos)
      << text;

  const RunsCsv read = ReadRunsCsv(dir.path() + "/runs.csv", written.study);
  EXPECT_EQ(read.index_names, written.index_names);
  ASSERT_EQ(read.records.size(), written.records.size());
  for (size_t i = 0; i < read.records.size(); ++i) {
    const RunRecord& a = read.records[i];
    const RunRecord& b = written.records[i];
    EXPECT_EQ(a.point, b.point);
    EXPECT_EQ(a.error, b.error);
    ASSERT_EQ(a.indices.size(), b.indices.size());
    for (size_t j = 0; j < a.indices.size(); ++j) {
      EXPECT_EQ(a.indices[j].first, b.indices[j].first);
      if (b.ok()) {
        EXPECT_EQ(a.indices[j].second, b.indices[j].second);  // bit for bit
      } else {
        EXPECT_TRUE(std::isnan(a.indices[j].second));
      }
    }
  }
}

// The study's file with `line` (from 0) replaced.
std::string WithLine(const std::string& text, int line, const std::string& replacement) {
  size_t start = 0;
  for (int i = 0; i < line; ++i) start = text.find('\n', start) + 1;
  return text.substr(0, start) + replacement + text.substr(text.find('\n', start));
}

TEST(RunsCsv, AFileThatIsNotThisStudysIsRefusedAtItsLine) {
  test_support::ScratchDir dir;
  const std::string path = dir.path() + "/runs.csv";
  WriteRunsCsv(path, Results());
  const std::string good = test_support::ReadFile(path);
  const std::string row1 =
      good.substr(good.find('\n') + 1, good.find('\n', good.find('\n') + 1) - good.find('\n') - 1);
  auto error_of = [&](const std::string& text) -> std::string {
    dir.Write("runs.csv", text);
    try {
      ReadRunsCsv(path, Study());
    } catch (const Error& error) {
      return error.what();
    }
    return "no error";
  };
  EXPECT_EQ(error_of(WithLine(good, 0, "index,status,a,b,ctrl/itae,isu,error")),
            path +
                ":1: error: expected the header of a runs.csv of this study: "
                "index,status,a,b,run_seed, the performance indices, error");
  EXPECT_EQ(error_of(WithLine(good, 1, "9" + row1.substr(1))),
            path + ":2: error: '9' is not a run of the study (it has 6)");
  // Line 4 is the row of run 3, after run 2's on lines 3 and 4 (its error holds a line break).
  EXPECT_EQ(error_of(WithLine(good, 4, "0" + row1.substr(1))),
            path + ":5: error: run 0 comes after run 2: rows go up by index");
  EXPECT_EQ(error_of(WithLine(good, 1, "0,ok,0.5" + row1.substr(row1.find(',', 5)))),
            path + ":2: error: run 0 has a = 0.5, but the study gives it " +
                FormatNumber(StudyRun(Study(), 0).values[0].second));
  EXPECT_EQ(error_of(WithLine(good, 1, row1 + ",")),
            path + ":2: error: expected 8 fields, found 9");
  EXPECT_EQ(error_of(WithLine(good, 1, row1.substr(0, row1.size()) + "x")),
            path + ":2: error: run 0 is ok with an error");
  EXPECT_EQ(error_of(""), path + ": error: the file is empty (expected the header of runs.csv)");
}

TEST(CsvText, QuotedFieldsAndTheirErrors) {
  const std::vector<CsvRecord> records =
      ParseCsvRecords("a,\"b,\"\"c\"\"\"\r\n\"\",\"x\ny\"\nlast", "t.csv");
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].fields, (std::vector<std::string>{"a", "b,\"c\""}));
  EXPECT_EQ(records[1].fields, (std::vector<std::string>{"", "x\ny"}));
  EXPECT_EQ(records[1].line, 2u);
  EXPECT_EQ(records[2].line, 4u);
  EXPECT_EQ(QuoteCsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  auto error_of = [](const std::string& text) -> std::string {
    try {
      ParseCsvRecords(text, "t.csv");
    } catch (const Error& error) {
      return error.what();
    }
    return "no error";
  };
  EXPECT_EQ(error_of("a\nb,\"open\n"), "t.csv:2:3: error: this quoted field is never closed");
  EXPECT_EQ(error_of("\"a\"b"),
            "t.csv:1:4: error: expected a comma or the end of the line after a closing quote");
  EXPECT_EQ(error_of("ab\"c"), "t.csv:1:3: error: a quote inside an unquoted field");
}

}  // namespace
}  // namespace blocksim
