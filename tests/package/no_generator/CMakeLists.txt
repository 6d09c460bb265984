# include(cmake/mpcgen.cmake) with no generator anywhere: configuring must stop and say how to
# get one (package.include_without_generator). No compiler is needed to get there.
cmake_minimum_required(VERSION 3.25)
project(mpcgen_no_generator LANGUAGES NONE)
include(${MPCGEN_SOURCE_DIR}/cmake/mpcgen.cmake)
