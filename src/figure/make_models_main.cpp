// animconv-make-models: writes the Jack-like figures of models/figures.json as glTF binaries.
#include <iostream>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "figure/generator.h"

int main(int argc, char** argv) {
  CLI::App app{"Generates the figure models (glTF 2.0 binaries) from their anthropometric parameters"};
  std::string figures = "models/figures.json";
  std::string out = "models";
  std::string only;
  // The last of a repeated option wins, so scripts/make-models can pass defaults first.
  app.add_option("--figures", figures, "the figures' parameters")
      ->capture_default_str()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("--out", out, "folder to write <model>.glb into")
      ->capture_default_str()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("--model", only, "write only this model");
  CLI11_PARSE(app, argc, argv);
  try {
    for (const auto& path : animconv::figure::writeFigureModels(figures, out, only)) std::cout << path.string() << "\n";
  } catch (const animconv::Error& e) {
    std::cerr << "animconv-make-models: " << e.what() << "\n";
    return e.isInputError() ? animconv::kExitBadInput : animconv::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "animconv-make-models: " << e.what() << "\n";
    return animconv::kExitFailure;
  }
  return 0;
}
