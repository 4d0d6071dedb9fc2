// A precomputed stream of tile-coded feature vectors for the bank benchmarks, so that tile
// coding is not timed and every workload sees the same kind of input: `variables` state
// variables in [0, 1] follow a reflecting Gaussian random walk and are tiled one by one
// (the paper's layout) with `tilings` grids of `resolution` tiles each, hashed into `memory`
// features plus a bias. The walk's step is given in tile widths; 0.25 changes about one in
// five active features per step (measured and reported as changed_fraction()).
// The stream is a palindrome s_0 .. s_{n-1}, s_{n-2} .. s_1, cycled, so that every pair of
// consecutive vectors (including the wrap) is one genuine step of the walk.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/features/tile_coder.h"
#include "core/rng.h"
#include "core/sparse_vector.h"

namespace horde::bench {

struct FeatureStreamSpec {
  std::size_t variables = 18;      // state variables, each tiled on its own
  std::uint32_t tilings = 16;      // grids per variable (a power of two)
  std::uint32_t resolution = 10;   // tiles across [0, 1]
  Index memory = 1000001;          // hashed features + the bias (index memory - 1)
  double step = 0.25;              // standard deviation of a variable's step, in tile widths
  std::size_t states = 2048;       // distinct states generated (the stream has 2·states − 2)
  std::uint64_t seed = 1;          // names the walk's random stream
};

class FeatureStream {
 public:
  explicit FeatureStream(const FeatureStreamSpec& spec) : spec_(spec), coder_(config(spec)) {
    Rng rng = Rng::stream(spec.seed, "bench.feature_stream");
    std::vector<double> x(spec.variables);
    for (double& v : x) v = rng.uniform();
    const double sigma = spec.step / spec.resolution;
    std::vector<std::vector<double>> walk;
    for (std::size_t t = 0; t < spec.states; ++t) {
      walk.push_back(x);
      for (double& v : x) {
        v += rng.normal(0, sigma);
        if (v < 0) v = -v;  // reflect at both ends
        if (v > 1) v = 2 - v;
      }
    }
    for (std::size_t t = 0; t < spec.states; ++t) push(walk[t]);
    for (std::size_t t = spec.states - 2; t >= 1; --t) push(walk[t]);
  }

  std::size_t size() const noexcept { return phi_.size(); }  // vectors in one cycle
  // φ at step t (cycled); phi(t + 1) is the next state's.
  const SparseVector& phi(std::size_t t) const noexcept { return phi_[t % phi_.size()]; }
  // The state variables at step t (for cumulants), in [0, 1].
  const std::vector<double>& state(std::size_t t) const noexcept { return state_[t % state_.size()]; }
  std::size_t active() const noexcept { return coder_.active_count(); }  // features per vector
  Index memory() const noexcept { return spec_.memory; }

  // Mean fraction of active features of φ(t+1) absent from φ(t), over one cycle.
  double changed_fraction() const {
    std::vector<std::uint8_t> mark(spec_.memory, 0);
    double changed = 0;
    for (std::size_t t = 0; t < size(); ++t) {
      const SparseVector& a = phi(t);
      const SparseVector& b = phi(t + 1);
      for (std::size_t k = 0; k < a.size(); ++k) mark[a.index(k)] = 1;
      for (std::size_t k = 0; k < b.size(); ++k) changed += mark[b.index(k)] ? 0 : 1;
      for (std::size_t k = 0; k < a.size(); ++k) mark[a.index(k)] = 0;
    }
    return changed / static_cast<double>(size() * active());
  }

  // Distinct feature indices the whole stream touches (what the banks make resident).
  std::size_t distinct_features() const {
    std::vector<std::uint8_t> seen(spec_.memory, 0);
    std::size_t n = 0;
    for (const SparseVector& p : phi_)
      for (std::size_t k = 0; k < p.size(); ++k)
        if (!seen[p.index(k)]) seen[p.index(k)] = 1, ++n;
    return n;
  }

 private:
  static TileCoderConfig config(const FeatureStreamSpec& spec) {
    TileCoderConfig c;
    c.input_count = static_cast<Index>(spec.variables);
    c.memory = spec.memory;
    c.bias = true;
    for (std::size_t v = 0; v < spec.variables; ++v) {
      TileGroup g;
      g.variables = {TileVariable{static_cast<Index>(v), 0.0, 1.0, spec.resolution, false}};
      g.tilings = spec.tilings;
      c.groups.push_back(g);
    }
    return c;
  }

  void push(const std::vector<double>& x) {
    SparseVector phi = coder_.make_output();
    coder_.encode(x.data(), phi);
    phi_.push_back(std::move(phi));
    state_.push_back(x);
  }

  FeatureStreamSpec spec_;
  TileCoder coder_;
  std::vector<SparseVector> phi_;
  std::vector<std::vector<double>> state_;
};

}  // namespace horde::bench
