#pragma once
// The model card: what a model is and what it can be asked for, from its own files. Architecture
// and size, text encoder and the actions and styles it knows (text/word_bridge.h), trained segment
// lengths, frame rate, skeleton, training steps and data, licence. Printed by `pcmdm info` and
// served at /api/model ("card") for the viewer's "Words the model knows".
#include <nlohmann/json.hpp>
#include <string>

#include "model/motion_model.h"

namespace pcmdm {

nlohmann::json model_card(const MotionModel& model);
std::string model_card_text(const nlohmann::json& card);  // the card as lines of "key: value"

}  // namespace pcmdm
