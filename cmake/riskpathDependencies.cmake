# The libraries riskpath links, found alike by its own build (CMakeLists.txt) and by a project that
# uses the installed package (riskpathConfig.cmake): all Debian packages (scripts/setup.sh).
#
# riskpath_find_dependencies([COMMAND]) calls COMMAND (default find_package ... REQUIRED; the
# package configuration passes find_dependency) for nlohmann_json (public: the result JSON),
# yaml-cpp, fmt, NLopt's C++ build and TBB (private, but on the link line of the static library), and
# makes the imported target GeographicLib::GeographicLib, which Debian's GeographicLib does not.

macro(riskpath_find_dependencies)
  set(_riskpath_find ${ARGN})
  if(NOT _riskpath_find)
    set(_riskpath_find find_package)
    set(_riskpath_required REQUIRED)
  else()
    set(_riskpath_required)
  endif()
  cmake_language(CALL ${_riskpath_find} nlohmann_json 3 ${_riskpath_required})
  cmake_language(CALL ${_riskpath_find} yaml-cpp ${_riskpath_required})
  cmake_language(CALL ${_riskpath_find} fmt ${_riskpath_required})
  # Debian's libnlopt-dev and libnlopt-cxx-dev both install an NLoptConfig.cmake; riskpath links the
  # C++ build's NLopt::nlopt_cxx.
  cmake_language(CALL ${_riskpath_find} NLopt CONFIG ${_riskpath_required}
                 PATHS ${RISKPATH_NLOPT_DIR} /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx /usr/lib/cmake/nlopt_cxx
                 NO_DEFAULT_PATH)
  # TBB: the one thread pool (src/detail/parallel.hpp), the planner's local searches side by side.
  cmake_language(CALL ${_riskpath_find} TBB CONFIG ${_riskpath_required})
  if(NOT TARGET GeographicLib::GeographicLib)
    find_library(RISKPATH_GEOGRAPHICLIB_LIBRARY GeographicLib)
    find_path(RISKPATH_GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/LocalCartesian.hpp)
    if(RISKPATH_GEOGRAPHICLIB_LIBRARY AND RISKPATH_GEOGRAPHICLIB_INCLUDE_DIR)
      add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
      set_target_properties(GeographicLib::GeographicLib PROPERTIES
        IMPORTED_LOCATION ${RISKPATH_GEOGRAPHICLIB_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES ${RISKPATH_GEOGRAPHICLIB_INCLUDE_DIR})
    elseif(_riskpath_required)
      message(FATAL_ERROR "riskpath: GeographicLib not found (apt-get install libgeographiclib-dev)")
    else()
      set(riskpath_FOUND FALSE)
      set(riskpath_NOT_FOUND_MESSAGE "GeographicLib not found (apt-get install libgeographiclib-dev)")
    endif()
  endif()
endmacro()
