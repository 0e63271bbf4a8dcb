// The noise schedule in double precision: cosine betas (improved DDPM), the DDPM posterior
// coefficients, and improved-DDPM timestep respacing, matching the authors' Python code.
#include <cmath>
#include <set>
#include <sstream>

#include "diffusion/gaussian_diffusion.h"
#include "util/error.h"

namespace pcmdm {

namespace {

// alpha_bar(t) = cos((t + s) / (1 + s) * pi / 2)^2 with s = 0.008 (Nichol & Dhariwal, Eq. 17).
double cosine_alpha_bar(double t) {
  const double pi = 3.14159265358979323846;
  return std::pow(std::cos((t + 0.008) / 1.008 * pi / 2.0), 2.0);
}

std::vector<int> parse_section_counts(const std::string& spec) {
  std::vector<int> counts;
  std::stringstream in(spec);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    int n = 0;
    try {
      n = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    check_input(used == item.size() && !item.empty() && n >= 1, "timestep respacing \"" + spec + "\"",
                "expected a step count like \"50\", \"ddim50\" or \"10,20,30\"");
    counts.push_back(n);
  }
  check_input(!counts.empty(), "timestep respacing", "empty spec");
  return counts;
}

// "ddimN": the stride i for which range(0, T, i) has exactly N elements.
std::vector<int64_t> ddim_timesteps(int num_timesteps, const std::string& spec) {
  const std::vector<int> counts = parse_section_counts(spec.substr(4));
  check_input(counts.size() == 1, "timestep respacing \"" + spec + "\"", "ddim takes one step count");
  for (int stride = 1; stride < num_timesteps; ++stride) {
    if ((num_timesteps + stride - 1) / stride == counts[0]) {
      std::vector<int64_t> steps;
      for (int t = 0; t < num_timesteps; t += stride) steps.push_back(t);
      return steps;
    }
  }
  fail_input("timestep respacing \"" + spec + "\"", "no integer stride gives " + std::to_string(counts[0]) + " of " +
                                                        std::to_string(num_timesteps) + " steps");
}

}  // namespace

std::vector<double> cosine_betas(int num_timesteps) {
  check_input(num_timesteps >= 1, "cosine schedule", "num_timesteps must be >= 1");
  std::vector<double> betas(static_cast<size_t>(num_timesteps));
  for (int i = 0; i < num_timesteps; ++i) {
    const double t1 = double(i) / num_timesteps, t2 = double(i + 1) / num_timesteps;
    betas[size_t(i)] = std::min(1.0 - cosine_alpha_bar(t2) / cosine_alpha_bar(t1), 0.999);
  }
  return betas;
}

// DDPM (Ho et al.), Eq. 6-7: q(x_{t-1} | x_t, x_0) = N(coef1 x_0 + coef2 x_t, beta~_t I).
Schedule make_schedule(const std::vector<double>& betas) {
  check_input(!betas.empty(), "schedule", "no betas");
  Schedule s;
  s.betas = betas;
  const size_t n = betas.size();
  double ac = 1.0;
  for (size_t i = 0; i < n; ++i) {
    check_input(betas[i] > 0.0 && betas[i] <= 1.0, "schedule", "betas must lie in (0, 1]");
    s.alphas_cumprod_prev.push_back(ac);
    ac *= 1.0 - betas[i];
    s.alphas_cumprod.push_back(ac);
  }
  for (size_t i = 0; i < n; ++i) {
    const double ac_t = s.alphas_cumprod[i], ac_prev = s.alphas_cumprod_prev[i];
    s.posterior_variance.push_back(betas[i] * (1.0 - ac_prev) / (1.0 - ac_t));
    s.posterior_mean_coef1.push_back(betas[i] * std::sqrt(ac_prev) / (1.0 - ac_t));
    s.posterior_mean_coef2.push_back((1.0 - ac_prev) * std::sqrt(1.0 - betas[i]) / (1.0 - ac_t));
  }
  // beta~_0 = 0, so its log is clipped to log(beta~_1) (only ever multiplied by zero noise).
  for (size_t i = 0; i < n; ++i) {
    const double v = (i == 0 && n > 1) ? s.posterior_variance[1] : s.posterior_variance[i];
    s.posterior_log_variance_clipped.push_back(std::log(v));
  }
  for (size_t i = 0; i < n; ++i) s.timestep_map.push_back(int64_t(i));
  return s;
}

// Each comma-separated section of the T steps gets its count of evenly strided steps, the stride
// rounded half-to-even (Python's round), as improved-DDPM's space_timesteps.
std::vector<int64_t> space_timesteps(int num_timesteps, const std::string& spec) {
  check_input(num_timesteps >= 1, "timestep respacing", "num_timesteps must be >= 1");
  if (spec.rfind("ddim", 0) == 0) return ddim_timesteps(num_timesteps, spec);
  const std::vector<int> counts = parse_section_counts(spec);
  const int sections = int(counts.size());
  const int size_per = num_timesteps / sections, extra = num_timesteps % sections;
  std::set<int64_t> steps;
  int start = 0;
  for (int i = 0; i < sections; ++i) {
    const int size = size_per + (i < extra ? 1 : 0);
    check_input(
        size >= counts[size_t(i)], "timestep respacing \"" + spec + "\"",
        "cannot take " + std::to_string(counts[size_t(i)]) + " steps from a section of " + std::to_string(size));
    const double stride = counts[size_t(i)] <= 1 ? 1.0 : double(size - 1) / (counts[size_t(i)] - 1);
    double cur = 0.0;
    for (int k = 0; k < counts[size_t(i)]; ++k) {
      steps.insert(start + int64_t(std::nearbyint(cur)));
      cur += stride;
    }
    start += size;
  }
  return {steps.begin(), steps.end()};
}

// SpacedDiffusion: keep the marginals alpha_bar at the kept steps, betas = 1 - ac[i] / ac[prev].
Schedule respace(const std::vector<double>& base_betas, const std::vector<int64_t>& use_timesteps) {
  const Schedule base = make_schedule(base_betas);
  const std::set<int64_t> keep(use_timesteps.begin(), use_timesteps.end());
  check_input(!keep.empty(), "timestep respacing", "no timesteps kept");
  check_input(*keep.begin() >= 0 && *keep.rbegin() < base.num_timesteps(), "timestep respacing",
              "timestep outside 0.." + std::to_string(base.num_timesteps() - 1));
  std::vector<double> betas;
  std::vector<int64_t> map;
  double last_ac = 1.0;
  for (int64_t t : keep) {
    const double ac = base.alphas_cumprod[size_t(t)];
    betas.push_back(1.0 - ac / last_ac);
    last_ac = ac;
    map.push_back(t);
  }
  Schedule s = make_schedule(betas);
  s.timestep_map = map;
  return s;
}

}  // namespace pcmdm
