// LAMMPS data files and snapshot files: exact round trips, LAMMPS read_data
// accepting what annulus-edmd writes, and a data file as a scene's initial
// state.
#include "data_file.h"
#include "placement.h"
#include "run.h"
#include "scene.h"
#include "snapshot_file.h"
#include "test_util.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace annulus::edmd::app::testing {
namespace {

  void expect_same_motion(const std::vector<ParticleState> &a, const std::vector<ParticleState> &b)
  {
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); i++) {
      SCOPED_TRACE(i);
      EXPECT_EQ(a[i].x, b[i].x);
      EXPECT_EQ(a[i].y, b[i].y);
      EXPECT_EQ(a[i].z, b[i].z);
      EXPECT_EQ(a[i].vx, b[i].vx);
      EXPECT_EQ(a[i].vy, b[i].vy);
      EXPECT_EQ(a[i].vz, b[i].vz);
    }
  }

  TEST(DataFile, RoundTripIsExact)
  {
    const auto dir = scratch_dir();
    const Scene s = load_scene(scene_file("monolayer.yaml"));
    const auto grains = place_grains(s);
    write_data_file(dir + "/state.data", s.engine, grains, 1.25);
    const DataFileGrains back = read_data_file(dir + "/state.data");
    expect_same_motion(back.particles, grains);
    for (size_t i = 0; i < grains.size(); i++) {
      ASSERT_EQ(back.diameters[i], s.engine.diameter);
      ASSERT_NEAR(back.densities[i] * s.grain_volume(), s.engine.mass, 1e-15 * s.engine.mass);
    }
    // The box encloses the annulus and the base's whole stroke.
    EXPECT_LE(back.box_lo[0], -s.engine.geometry.outer_radius());
    EXPECT_GE(back.box_hi[1], s.engine.geometry.outer_radius());
    EXPECT_LE(back.box_lo[2], -s.engine.drive.amplitude());
  }

  TEST(DataFile, IsTheInitialStateOfAScene)
  {
    const auto dir = scratch_dir();
    const Scene placed = load_scene(scene_file("monolayer.yaml"));
    const auto grains = place_grains(placed);
    write_data_file(dir + "/state.data", placed.engine, grains, 0.0);
    const Scene from_file =
        load_scene(scene_file("monolayer.yaml"),
                   {parse_override("initial={data_file: " + dir + "/state.data}")});
    EXPECT_EQ(from_file.initial.data_file, dir + "/state.data");
    expect_same_motion(initial_state(from_file), grains);
  }

  TEST(DataFile, PeriodicBoxKeepsTheBox)
  {
    const auto dir = scratch_dir();
    EngineConfig box;
    box.domain = Domain::PeriodicBox;
    box.gravity = 0.0;
    box.diameter = 1.0;
    box.mass = 2.0;
    box.box[0] = 5.0;
    box.box[1] = 6.0;
    box.box[2] = 7.0;
    ParticleState p{};
    p.x = -0.5;    // wrapped into [0, 5) on writing
    p.y = 1.0;
    p.z = 6.5;
    p.vx = 0.25;
    write_data_file(dir + "/box.data", box, {p}, 0.0);
    const DataFileGrains back = read_data_file(dir + "/box.data");
    EXPECT_EQ(back.particles[0].x, 4.5);
    EXPECT_EQ(back.particles[0].vx, 0.25);
    EXPECT_EQ(back.box_hi[2] - back.box_lo[2], 7.0);
  }

  // LAMMPS reads the file with atom_style sphere: all atoms inside the box
  // and the total mass N m (mass = density pi sigma^3 / 6); and the data
  // file LAMMPS writes back is read by annulus-edmd as the same state.
  TEST(DataFile, LammpsReadDataAcceptsItAndWritesItBack)
  {
    const auto dir = scratch_dir();
    const Scene s = load_scene(scene_file("monolayer.yaml"));
    const auto grains = place_grains(s);
    write_data_file(dir + "/state.data", s.engine, grains, 0.0);
    write_text(dir + "/in.read", "units si\natom_style sphere\nboundary f f f\nread_data " + dir +
                                     "/state.data\nvariable total equal mass(all)\n"
                                     "print \"total mass $(v_total:%.15g)\"\nwrite_data " +
                                     dir + "/lammps.data\n");
    const std::string command = std::string(LAMMPS_EXECUTABLE) + " -in " + dir +
                                "/in.read -log none -nocite > " + dir + "/lammps.out 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << read_text(dir + "/lammps.out");
    const std::string output = read_text(dir + "/lammps.out");
    EXPECT_NE(output.find("661 atoms"), std::string::npos) << output;
    const auto at = output.find("total mass ");
    ASSERT_NE(at, std::string::npos) << output;
    EXPECT_NEAR(std::stod(output.substr(at + 11)), 661 * s.engine.mass,
                1e-12 * 661 * s.engine.mass);
    expect_same_motion(read_data_file(dir + "/lammps.data").particles, grains);
  }

  SnapshotFile of_grains(const Snapshot &s)
  {
    SnapshotFile file;
    file.state = s;
    file.has_grains = true;
    file.diameter = 0.005;
    file.mass = 1.874e-4;
    return file;
  }

  TEST(Snapshot, RoundTripIsBitwise)
  {
    const auto dir = scratch_dir();
    Snapshot s;
    s.time = 0.1 + 0.2;    // not a short decimal
    s.tallies.events = 123456789012345ULL;
    s.tallies.grain.collisions = 7;
    s.tallies.grain.impacts = 6;
    s.tallies.grain.tc_elastic = 3;
    s.tallies.lid.collisions = 1;
    s.tallies.work_base = 1.0 / 3.0;
    s.tallies.outer.dissipated = -2.0e-300;    // a restitution above 1 injects energy
    s.tallies.outer.restitution_excess = std::nextafter(0.5, 1.0);
    s.tallies.base.impact_energy = 1e-9 / 7.0;
    s.tallies.inner.rebound_energy = 5e-324;
    s.tallies.grain_virial = 1e-7;
    s.tallies.base.rough = 5;
    s.tallies.base.sliding = 2;
    s.tallies.base.tangential_dissipated = 1e-11 / 3.0;
    s.max_overlap_seen = 3e-13;
    for (int i = 0; i < 3; i++) {
      ParticleState p{};
      p.x = std::nextafter(0.01 * i, 1.0);
      p.y = -M_PI * 1e-3;
      p.z = 5e-324 * i;    // subnormal
      p.vx = 1e300;
      p.vy = -0.0;
      p.vz = std::sqrt(2.0);
      p.t_local = 0.3 - 1e-17 * i;
      p.t_last_collision = i == 0 ? -INFINITY : 0.25;
      p.collisions = 42 + i;
      p.wx = -1.0 / 3.0;
      p.wz = 1e-310 * i;    // subnormal
      s.particles.push_back(p);
    }
    write_snapshot(dir + "/s.snapshot", of_grains(s));
    const Snapshot back = read_snapshot(dir + "/s.snapshot");
    EXPECT_EQ(std::memcmp(&back.time, &s.time, sizeof s.time), 0);
    EXPECT_EQ(std::memcmp(&back.tallies, &s.tallies, sizeof s.tallies), 0);
    EXPECT_EQ(back.max_overlap_seen, s.max_overlap_seen);
    ASSERT_EQ(back.particles.size(), s.particles.size());
    for (size_t i = 0; i < s.particles.size(); i++)
      EXPECT_EQ(std::memcmp(&back.particles[i], &s.particles[i], sizeof(ParticleState)), 0) << i;
  }

  // Issue 15, items 6 and 13: the snapshot carries its grains and the
  // fields' averaging window, every value bitwise.
  TEST(Snapshot, GrainsAndFieldWindowRoundTripBitwise)
  {
    const auto dir = scratch_dir();
    Snapshot s;
    s.time = 0.5;
    s.particles.resize(1);
    SnapshotFile file = of_grains(s);
    file.domain = Domain::PeriodicBox;
    file.mass = 1.0 / 3.0;
    FieldWindowState w;
    w.signature = "grid 2 1 4 weighting centre";
    w.samples = 7;
    w.samples_in_block = 1;
    w.current_block = {0.0, -0.0, 1e-300, 1.0 / 7.0};
    w.blocks = {{1, 2, 3, 4}, {0.1, 0.2, 0.3, -5e-324}, {0, 0, 0, 0}};
    w.sector_counts = {3, 0, 1, 2};
    w.start_tallies.events = 99;
    w.start_tallies.outer.grazes = 12;
    w.start_tallies.inner.restitution_excess = -1.0 / 3.0;
    file.fields = w;
    write_snapshot(dir + "/s.snapshot", file);
    const SnapshotFile back = read_snapshot_file(dir + "/s.snapshot");
    EXPECT_TRUE(back.has_grains);
    EXPECT_EQ(back.domain, Domain::PeriodicBox);
    EXPECT_EQ(back.diameter, 0.005);
    EXPECT_EQ(back.mass, 1.0 / 3.0);
    ASSERT_TRUE(back.fields.has_value());
    EXPECT_EQ(back.fields->signature, w.signature);
    EXPECT_EQ(back.fields->samples, 7);
    EXPECT_EQ(back.fields->samples_in_block, 1);
    auto bitwise = [](const std::vector<double> &a, const std::vector<double> &b) {
      return a.size() == b.size() &&
             std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
    };
    EXPECT_TRUE(bitwise(back.fields->current_block, w.current_block));
    ASSERT_EQ(back.fields->blocks.size(), 3u);
    for (int b = 0; b < 3; b++) EXPECT_TRUE(bitwise(back.fields->blocks[b], w.blocks[b])) << b;
    EXPECT_TRUE(bitwise(back.fields->sector_counts, w.sector_counts));
    EXPECT_EQ(std::memcmp(&back.fields->start_tallies, &w.start_tallies, sizeof(Tallies)), 0);
  }

  // The text of a snapshot file of `grains` grains, written in dir.
  std::string snapshot_text(const std::string &dir, std::size_t grains)
  {
    Snapshot s;
    s.particles.resize(grains);
    write_snapshot(dir + "/s.snapshot", of_grains(s));
    return read_text(dir + "/s.snapshot");
  }

  // Reading `cut_text` as a snapshot file fails: truncated, at line `line`.
  void expect_truncated_at(const std::string &dir, const std::string &cut_text, int line)
  {
    write_text(dir + "/cut.snapshot", cut_text);
    try {
      read_snapshot(dir + "/cut.snapshot");
      FAIL() << "a truncated snapshot was read";
    } catch (const InputError &e) {
      const std::string expected =
          "cut.snapshot:" + std::to_string(line) + ": the snapshot is truncated";
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }

  // A snapshot is written whole: without its end line it was cut.
  TEST(Snapshot, AFileWithoutItsEndIsTruncated)
  {
    const auto dir = scratch_dir();
    std::string text = snapshot_text(dir, 1);
    text.erase(text.rfind("end\n"));
    expect_truncated_at(dir, text, 8);
  }

  TEST(Snapshot, TruncatedFileNamesTheMissingLine)
  {
    const auto dir = scratch_dir();
    std::string text = snapshot_text(dir, 2);
    std::size_t cut = 0;    // after line 7, the first particle
    for (int line = 0; line < 7; line++) cut = text.find('\n', cut) + 1;
    text.erase(cut);
    expect_truncated_at(dir, text, 8);
  }

}    // namespace
}    // namespace annulus::edmd::app::testing
