// Throughput of the reference event-driven engine (tests/edmd/engine) on the
// bulk benchmark and the annulus scenes; see README.md for the figures.
//
//   edmd_bench [--quick] [--robust] [--wall]
//     --quick   fewer events per measurement (a smoke run)
//     --robust  also the 1e7-event run of the dissipative four-layer bed
//     --wall    time by the wall clock instead of the thread's CPU time
//
// The CPU time of the thread is the default: on a shared machine it leaves
// out the time the benchmark waits for a core (other jobs sharing the
// caches still show).
#include "edmd_engine.h"
#include "edmd_placement.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <limits>
#include <string>

using namespace annulus;
using namespace annulus::edmd;

namespace {

constexpr double kSigma = reference::kDiameter, kInf = std::numeric_limits<double>::infinity();

bool use_wall_clock = false;

// Seconds on the wall clock or of this thread's CPU time (--wall).
double now_seconds()
{
  if (use_wall_clock)
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct Measurement {
  std::uint64_t events = 0;
  double seconds = 0.0, simulated = 0.0;    // run time (CPU or wall clock), simulated
};

Measurement time_events(Engine &engine, std::uint64_t events)
{
  const std::uint64_t e0 = engine.tallies().events;
  const double t0 = engine.time();
  const double start = now_seconds();
  engine.run_until(kInf, events);
  Measurement m;
  m.seconds = now_seconds() - start;
  m.events = engine.tallies().events - e0;
  m.simulated = engine.time() - t0;
  return m;
}

void print(const char *name, std::size_t n, const Measurement &m)
{
  std::printf("%-26s N=%6zu  %9.3g events/s  %8.1f ns/event  %9.3g events/sim-s  %8.3g s/sim-s\n",
              name, n, m.events / m.seconds, 1e9 * m.seconds / m.events, m.events / m.simulated,
              m.seconds / m.simulated);
  std::fflush(stdout);
}

// Placed on a loose lattice, then settled for `settle` simulated seconds
// (untimed) before the measurement; the event mix is of the measurement.
Measurement run_scene(const char *name, const EngineConfig &c, std::size_t n, double settle,
                      std::uint64_t events)
{
  Engine engine(c, lattice_in_annulus(c, n, 0.1, 42));
  engine.run_until(settle);
  const Tallies a = engine.tallies();
  const Measurement m = time_events(engine, events);
  print(name, n, m);
  const Tallies d = engine.tallies().since(a);
  const double per = 1.0 / double(d.events);
  const std::uint64_t collisions = d.collisions() - d.lid.collisions;
  std::printf("%26s   per event: grain %.2f base %.3f walls %.3f crossings %.2f; tc-elastic "
              "%.1f%% of collisions; max overlap %.1e sigma\n",
              "", per * double(d.grain.collisions), per * double(d.base.collisions),
              per * double(d.inner.collisions + d.outer.collisions), per * double(d.cell_crossings),
              100.0 * double(d.tc_elastic()) / double(collisions), engine.max_overlap_seen());
  return m;
}

}    // namespace

int main(int argc, char **argv)
{
  bool quick = false, robust = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0)
      quick = true;
    else if (std::strcmp(argv[i], "--robust") == 0)
      robust = true;
    else if (std::strcmp(argv[i], "--wall") == 0)
      use_wall_clock = true;
    else {
      std::fprintf(stderr, "usage: %s [--quick] [--robust] [--wall]\n", argv[0]);
      return 2;
    }
  }
  const std::uint64_t events = quick ? 200000 : 2000000;

  // (a) Bulk: elastic spheres, periodic box, N = 2916 (FCC 9^3 x 4),
  // n sigma^3 = 0.5, T = 1; melted for 2e5 events before timing.
  // (a') The same with rough grains (docs/physics.rst section 8), beside it:
  // perfectly rough and elastic (beta0 = 1, no sliding, the energy kept),
  // and glass-like (mu 0.1, beta0 0.2, cooling: events/s do not depend on
  // the temperature), each timed right after a smooth run of its own.
  auto bulk = [&](const char *name, const Roughness &rough) {
    EngineConfig c = elastic_box();
    c.rough_grain = rough;
    Engine engine(c, fcc_in_box(c, 9, 0.5, 1.0, 1));
    engine.run_until(kInf, 200000);
    const Measurement m = time_events(engine, events);
    print(name, engine.size(), m);
    return m.seconds / m.events;
  };
  bulk("bulk n=0.5 elastic", Roughness{});
  for (const Roughness &rough : {Roughness{1e9, 1.0}, Roughness{0.1, 0.2}}) {
    const double smooth = bulk("bulk n=0.5 elastic", Roughness{});
    char name[64];
    std::snprintf(name, sizeof name, "bulk rough mu=%g beta0=%g", rough.friction,
                  rough.tangential_restitution);
    const double cost = bulk(name, rough);
    std::printf("%26s   cost per event relative to smooth: %.3f\n", "", cost / smooth);
  }

  // (b) The annulus scenes (sigma 5 mm, R_i = 3.5 sigma, R_o = 14.5 sigma).
  const double settle = quick ? 0.1 : 0.2;
  run_scene("four layers (0.2/0.6)", reference_annulus(0.302 * kSigma, 0.2, 0.6), 2644, settle,
            events);
  run_scene("monolayer (0.79/0.79)", reference_annulus(1.12e-3, 0.79, 0.79), 661, settle, events);
  {
    EngineConfig c = reference_annulus(1.12e-3, 0.79, 0.79);
    c.rough_grain = {0.092, 0.21};
    c.rough_base = c.rough_inner = c.rough_outer = {0.1, 0.3};
    run_scene("monolayer rough", c, 661, settle, events);
  }

  // Cost per event against N, two ways: (1) four-layer beds in annuli of
  // growing area (R_i = 3.5 sigma, R_o chosen for N / 661 times the
  // reference area / 4), the same bed at every N; (2) beds N / 661 layers
  // deep in the reference annulus, denser and more collisional with depth.
  const std::size_t sizes[] = {661, 2644, 10576, 26440};
  std::printf("\ncost per event vs N, four-layer beds in wider annuli:\n");
  double first = 0.0;
  for (std::size_t n : sizes) {
    EngineConfig c = reference_annulus(0.302 * kSigma, 0.2, 0.6);
    const double ri = reference::kInnerRadiusDiameters, ro = reference::kOuterRadiusDiameters,
                 area = (ro * ro - ri * ri) * n / 2644.0;
    c.geometry = AnnulusGeometry(c.geometry.inner_radius(), std::sqrt(ri * ri + area) * kSigma);
    const Measurement m = run_scene("4 layers, wider annulus", c, n, settle, events);
    const double cost = m.seconds / m.events;
    if (first == 0.0) first = cost;
    std::printf("%26s   R_o = %.1f sigma; cost relative to N=661: %.2f\n", "",
                c.geometry.outer_radius() / kSigma, cost / first);
  }
  std::printf("\ncost per event vs N, deeper beds (N / 661 layers) in the reference annulus:\n");
  first = 0.0;
  for (std::size_t n : sizes) {
    const Measurement m =
        run_scene("deep bed", reference_annulus(0.302 * kSigma, 0.2, 0.6), n, settle, events);
    const double cost = m.seconds / m.events;
    if (first == 0.0) first = cost;
    std::printf("%26s   cost relative to N=661: %.2f\n", "", cost / first);
  }

  if (robust) {
    // The dissipative bed of the robustness test, 1e7 events in 1e6 chunks.
    std::printf("\nfour layers, e_iw = e_ow = 0.2, 1e7 events:\n");
    const EngineConfig c = reference_annulus(0.302 * kSigma, 0.2, 0.2);
    Engine engine(c, lattice_in_annulus(c, 2644, 0.1, 7));
    engine.run_until(0.2);
    double least = kInf, seconds = 0.0;
    for (int chunk = 0; chunk < 10; ++chunk) {
      const Measurement m = time_events(engine, 1000000);
      least = std::min(least, m.simulated);
      seconds += m.seconds;
    }
    std::printf("  simulated time per 1e6 events: at least %.3g s; %.3g events/s; max overlap "
                "%.2g sigma; t = %.3g s\n",
                least, 1e7 / seconds, engine.max_overlap_seen(), engine.time());
  }
  return 0;
}
