# eldyn_ilqr: iLQR trajectory optimisation on eldyn's derivatives of forward dynamics
# (docs/derivatives.md), linked against the library as a user links it (its public API only).
add_executable(eldyn_ilqr ilqr.cpp)
target_link_libraries(eldyn_ilqr PRIVATE eldyn CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(eldyn_ilqr PRIVATE -Wall -Wextra)
# the bundled Panda, when models/panda.urdf is not under the working directory
target_compile_definitions(eldyn_ilqr PRIVATE ELDYN_EXAMPLE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
