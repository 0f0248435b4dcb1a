// bench_codegen's build step: the generated code of one model, as `eldyn codegen --derivatives`
// writes it.
//   bench_codegen_write MODEL DIR NAME  ->  DIR/NAME.h, DIR/NAME.cpp, DIR/NAME.json
// NAME.json: the operation counts of each function ({"mass_matrix": {"adds", "muls", "trig",
// "temporaries"}, ...}) and the time the derivation and generation took.
#include <chrono>
#include <eldyn/io/load.hpp>
#include <eldyn/symbolic/codegen.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <exception>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

int main(int argc, char** argv) try {
  if (argc != 4) {
    std::cerr << "usage: bench_codegen_write MODEL DIR NAME\n";
    return 2;
  }
  const std::string model_file = argv[1], dir = argv[2], name = argv[3];
  const auto start = std::chrono::steady_clock::now();
  const eldyn::Model model = eldyn::load_model(model_file);
  const eldyn::symbolic::Derivation d = eldyn::symbolic::derive(model);
  const eldyn::symbolic::GeneratedCode code =
      eldyn::symbolic::generate_cpp(model, d, name, eldyn::symbolic::Source::cheaper,
                                    /*regressor=*/false, /*derivatives=*/true);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ofstream(dir + "/" + name + ".h") << code.header;
  std::ofstream(dir + "/" + name + ".cpp") << code.source;
  nlohmann::json ops;
  for (const eldyn::symbolic::GeneratedFunction& f : code.functions)
    ops[f.name.substr(name.size() + 1)] = {{"adds", f.ops.adds},
                                           {"muls", f.ops.muls},
                                           {"trig", f.ops.trig},
                                           {"temporaries", f.ops.temporaries}};
  std::ofstream(dir + "/" + name + ".json")
      << nlohmann::json{{"model", model_file}, {"n", code.n}, {"seconds", seconds}, {"ops", ops}}
             .dump(1)
      << "\n";
  return 0;
} catch (const std::exception& e) {
  std::cerr << "bench_codegen_write: " << e.what() << "\n";
  return 1;
}
