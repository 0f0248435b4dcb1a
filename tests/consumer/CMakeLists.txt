# A user's project: finds the installed eldyn and builds consumer.cpp with the user's flags
# (CMAKE_CXX_FLAGS), warnings as errors. Configured by tests/consumer/run.sh.
cmake_minimum_required(VERSION 3.25)
project(eldyn_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(eldyn REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE eldyn::eldyn)
target_compile_options(consumer PRIVATE -Wall -Wextra -Werror)
