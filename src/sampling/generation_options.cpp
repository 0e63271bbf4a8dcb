#include "sampling/generation_options.h"

namespace pcmdm {

nlohmann::json settings_json(const GenerationOptions& o) {
  return {{"sampler", o.sampler},
          {"steps", o.steps},
          {"ddim", o.ddim},
          {"guidance", o.guidance_scale},
          {"seed", o.seed},
          {"transition_frames", o.sampler_options.transition_frames},
          {"inpaint_frames", o.sampler_options.inpaint_frames}};
}

}  // namespace pcmdm
