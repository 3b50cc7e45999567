# The command-line front of every Unison program (player, coach, tools): Boost.program_options
# with --help, an optional `--config FILE` of `name = value` lines, and errors that name the
# program, the file and the line.
unison_add_library(cli SOURCES src/options.cpp DEPS unison::base Boost::program_options)
