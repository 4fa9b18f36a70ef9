// Whole runs of the program: the monolayer scene for a few tenths of a
// second (log, fields, data file, snapshot), and a restart from a snapshot
// continuing exactly as the uninterrupted run.
#include "data_file.h"
#include "run_log.h"
#include "scene.h"
#include "snapshot_file.h"
#include "test_util.h"

#include <cstring>

namespace annulus::edmd::app::testing {
namespace {

  size_t data_rows(const std::vector<std::string> &lines)
  {
    return std::count_if(lines.begin(), lines.end(),
                         [](const std::string &l) { return !l.empty() && l[0] != '#'; });
  }

  std::vector<std::string> words(const std::string &line)
  {
    std::istringstream in(line);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
  }

  TEST(Run, ShortMonolayerWritesLogFieldsDataAndSnapshot)
  {
    const auto dir = scratch_dir();
    // 0.1 s to settle, 0.2 s of samples every 2 ms in blocks of 10.
    const ProgramResult r = run({scene_file("monolayer.yaml"), "-q", "-o", dir, "--set",
                                 "run.equilibration=0.1", "--set", "run.averaging=0.2", "--set",
                                 "binning.block=10", "--set", "output.log_interval=0.05"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");    // --quiet
    EXPECT_EQ(r.err, "");

    const auto log = lines_of(dir + "/log.edmd");
    const auto header = std::find(log.begin(), log.end(), std::string(RunLog::column_names()));
    ASSERT_NE(header, log.end());
    // Rows at 0, 0.05, ..., 0.3 s, each with a value per column.
    std::vector<std::string> rows;
    std::copy_if(header + 1, log.end(), std::back_inserter(rows),
                 [](const std::string &l) { return l[0] != '#'; });
    ASSERT_EQ(rows.size(), 7u);
    EXPECT_EQ(words(rows.front())[0], "0");
    EXPECT_NEAR(std::stod(words(rows.back())[0]), 0.3, 1e-12);
    for (const auto &row : rows) EXPECT_EQ(words(row).size(), words(*header).size()) << row;
    EXPECT_GT(std::stoull(words(rows.back())[1]), 0u);    // events happened
    // The energy columns balance: E - E(0) = W_base - sum of the dissipations.
    auto column = [&](const std::string &row, const std::string &name) {
      const auto names = words(*header);
      const auto at = std::find(names.begin(), names.end(), name) - names.begin();
      return std::stod(words(row).at(at));
    };
    const double energy_change = column(rows.back(), "E_kin[J]") + column(rows.back(), "E_pot[J]") -
                                 column(rows.front(), "E_kin[J]") -
                                 column(rows.front(), "E_pot[J]");
    double dissipated = 0.0;
    for (const char *d : {"D_grain[J]", "D_base[J]", "D_inner[J]", "D_outer[J]", "D_lid[J]"})
      dissipated += column(rows.back(), d);
    const double work = column(rows.back(), "W_base[J]");
    EXPECT_GT(work, 0.0);
    EXPECT_NEAR(energy_change, work - dissipated, 1e-8 * work);

    const auto fields = lines_of(dir + "/fields.txt");
    ASSERT_GT(fields.size(), 12u);
    EXPECT_EQ(fields[0], "# USER-ANNULUS fields, format 2: (r, z) bins");
    EXPECT_EQ(fields[1], "# source: annulus-edmd");
    EXPECT_NE(std::find(fields.begin(), fields.end(),
                        "# samples: 100 blocks: 10 samples_per_block: 10 weighting: centre "
                        "min_weight: 10"),
              fields.end());
    const auto columns = std::find_if(fields.begin(), fields.end(), [](const std::string &l) {
      return l.rfind("# columns: ", 0) == 0;
    });
    ASSERT_NE(columns, fields.end());
    const size_t ncolumns = words(*columns).size() - 2;
    EXPECT_EQ(ncolumns, 40u);
    EXPECT_EQ(data_rows(fields), 22u * 20u);    // nr x nz of the scene's grid
    for (auto it = columns + 1; it != fields.end(); ++it) ASSERT_EQ(words(*it).size(), ncolumns);
    EXPECT_EQ(data_rows(lines_of(dir + "/fields.txt.z")), 20u);
    EXPECT_EQ(data_rows(lines_of(dir + "/fields.txt.r")), 22u);
    EXPECT_EQ(data_rows(lines_of(dir + "/fields.txt.rolls")), 10u);     // one per block
    EXPECT_EQ(data_rows(lines_of(dir + "/fields.txt.blocks")), 20u);    // count and j_z per block

    EXPECT_EQ(read_data_file(dir + "/final.data").particles.size(), 661u);
    EXPECT_EQ(read_data_file(dir + "/equilibrated.data").particles.size(), 661u);
    const Snapshot end = read_snapshot(dir + "/final.snapshot");
    EXPECT_NEAR(end.time, 0.3, 1e-12);
    EXPECT_EQ(end.particles.size(), 661u);
  }

  // run(0 -> 2T) equals run(0 -> T) + restart + run(T -> 2T), bitwise: the
  // snapshot carries the whole state and the stops of the two runs differ.
  // A run restarted from its snapshot ends bitwise as the run straight
  // through; `extra` options are added to every run.
  void check_restart_continues_exactly(const std::vector<std::string> &extra)
  {
    const auto dir = scratch_dir();
    std::vector<std::string> common = {"-q",
                                       "--set",
                                       "output.fields=none",
                                       "--set",
                                       "run.equilibration=0",
                                       "--set",
                                       "output.log_interval=0.03"};
    common.insert(common.end(), extra.begin(), extra.end());
    auto with = [&](std::vector<std::string> args) {
      return run_on("monolayer.yaml", std::move(args), common);
    };
    ProgramResult r = with({"-o", dir + "/whole", "--set", "run.averaging=0.2"});
    ASSERT_EQ(r.status, 0) << r.err;
    r = with({"-o", dir + "/first", "--set", "run.averaging=0.1"});
    ASSERT_EQ(r.status, 0) << r.err;
    r = with({"-o", dir + "/second", "--set", "run.averaging=0.2", "--restart",
              dir + "/first/final.snapshot"});
    ASSERT_EQ(r.status, 0) << r.err;

    const Snapshot whole = read_snapshot(dir + "/whole/final.snapshot");
    const Snapshot continued = read_snapshot(dir + "/second/final.snapshot");
    EXPECT_EQ(whole.time, continued.time);
    // Collisions and energies bitwise. Not the events: the engine rebuilds its
    // cell lists on a restart, which may count a few more cell crossings.
    const Tallies &a = whole.tallies, &b = continued.tallies;
    auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof(double)) == 0; };
    for (const ContactKind &k : kContactKinds) {
      const ContactTally &x = a.*k.tally, &y = b.*k.tally;
      EXPECT_EQ(x.collisions, y.collisions) << k.name;
      EXPECT_EQ(x.impacts, y.impacts) << k.name;
      EXPECT_EQ(x.tc_elastic, y.tc_elastic) << k.name;
      EXPECT_EQ(x.rough, y.rough) << k.name;
      EXPECT_EQ(x.sliding, y.sliding) << k.name;
      for (auto energy :
           {&ContactTally::dissipated, &ContactTally::impact_energy, &ContactTally::rebound_energy,
            &ContactTally::restitution_excess, &ContactTally::tangential_dissipated})
        EXPECT_TRUE(same(x.*energy, y.*energy)) << k.name;
    }
    EXPECT_TRUE(same(a.work_base, b.work_base));
    EXPECT_TRUE(same(a.grain_virial, b.grain_virial));
    EXPECT_EQ(whole.max_overlap_seen, continued.max_overlap_seen);
    ASSERT_EQ(whole.particles.size(), continued.particles.size());
    size_t differing = 0;
    for (size_t i = 0; i < whole.particles.size(); i++)
      differing +=
          std::memcmp(&whole.particles[i], &continued.particles[i], sizeof(ParticleState)) != 0;
    EXPECT_EQ(differing, 0u);
    EXPECT_EQ(read_text(dir + "/whole/final.data"), read_text(dir + "/second/final.data"));
  }

  TEST(Run, RestartContinuesExactly)
  {
    check_restart_continues_exactly({});
  }

  // Rough grains and boundaries: the spins and the rough-contact tallies
  // travel in the snapshot too.
  TEST(Run, RoughRestartContinuesExactly)
  {
    std::vector<std::string> rough;
    for (const char *kind : {"grain", "base", "inner", "outer"})
      for (const std::string &value : {std::string("mu=0.1"), std::string("beta0=0.3")})
        rough.insert(rough.end(), {"--set", std::string("friction.") + kind + "." + value});
    check_restart_continues_exactly(rough);
  }

}    // namespace
}    // namespace annulus::edmd::app::testing
