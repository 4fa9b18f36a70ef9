// annulus-edmd: runs a scene file with the reference event-driven engine.
#include "program.h"

#include <iostream>
#include <unistd.h>

int main(int argc, char **argv)
{
  return annulus::edmd::app::run_program(argc, argv, std::cout, std::cerr,
                                         isatty(STDERR_FILENO) != 0);
}
