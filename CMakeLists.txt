cmake_minimum_required(VERSION 3.25)
project(formation LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries also link into the Python module (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FORMATION_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The sanitizer stage runs only the tests, so scripts/sanitize.sh leaves the benchmarks out.
option(FORMATION_BENCHMARKS "Build the benchmarks in bench/" ON)
if(FORMATION_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(mujoco REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# oneTBB: the thread pool that steps the islands (flight/island_physics.h).
find_package(TBB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
# The viewer's window (render/viewer_window.h): Debian's libglfw3-dev, its CMake package.
find_package(glfw3 3.3 REQUIRED)
# dlib's Hungarian algorithm (fleet/slot_assignment.cc) is a header template: no library to link.
find_path(DLIB_INCLUDE_DIR dlib/optimization/max_cost_assignment.h)
if(NOT DLIB_INCLUDE_DIR)
  message(FATAL_ERROR "dlib/optimization/max_cost_assignment.h not found: install libdlib-dev "
                      "(scripts/setup.sh does)")
endif()

add_compile_options(-Wall -Wextra)

add_subdirectory(src)
add_subdirectory(render)
if(FORMATION_BENCHMARKS)
  add_subdirectory(bench)
endif()
# The Python module loads into a plain python3, which cannot load a module built with ASan (the
# sanitizer runtime must be the first library of the process), so the ASan build has none.
if(NOT FORMATION_SANITIZE)
  add_subdirectory(python)
endif()

enable_testing()
add_subdirectory(tests)
