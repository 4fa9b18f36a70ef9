// The command line of annulus-edmd (docs/annulus_edmd.rst), as a function
// that the tests call like the program.
#ifndef ANNULUS_EDMD_APP_PROGRAM_H
#define ANNULUS_EDMD_APP_PROGRAM_H

#include <ostream>

namespace annulus::edmd::app {

// Parses the arguments, runs the scene and returns the exit status: 0 on
// success, 1 on an error in the input or the run, 2 on a bad command line,
// 128 + the signal (143, 130) for a run stopped by SIGTERM or SIGINT.
// Every error is reported on `err` as "annulus-edmd: error: ...", never
// thrown. terminal: `err` is a terminal (a progress line is drawn on it).
int run_program(int argc, const char *const argv[], std::ostream &out, std::ostream &err,
                bool terminal = false);

}    // namespace annulus::edmd::app

#endif
