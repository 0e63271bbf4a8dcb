// pcmdm info: the model card (model/model_card.h): what the model is and what it can be asked for.
#include <cstdio>
#include <memory>

#include "cli/command.h"
#include "model/model_card.h"

namespace pcmdm::cli {
namespace {

struct InfoArgs {
  std::string model;
  bool json = false;
};

void run_info(const InfoArgs& a) {
  const MotionModel model = MotionModel::load(a.model, torch::kCPU);
  const nlohmann::json card = model_card(model);
  if (a.json) {
    std::printf("%s\n", card.dump(2).c_str());
    return;
  }
  std::printf("model: %s\n%s", a.model.c_str(), model_card_text(card).c_str());
}

void setup(CLI::App& app) {
  auto a = std::make_shared<InfoArgs>();
  auto* sub = app.add_subcommand(
      "info",
      "Print the model card: architecture, text encoder and the actions and styles it knows, segment "
      "lengths, fps, skeleton, training, licence");
  sub->add_option("--model", a->model, "Model folder (model.json + model.safetensors) or checkpoint")->required();
  sub->add_flag("--json", a->json, "The card as JSON (what the viewer shows)");
  sub->callback([a] { run_info(*a); });
}

}  // namespace

PCMDM_REGISTER_COMMAND(setup, 35);

}  // namespace pcmdm::cli
