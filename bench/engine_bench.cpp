// Google Benchmark for the engine: build and check of corpus and case-study models, with
// states and transitions as counters. The table with peak memory per model is bench/engine.py.
#include <benchmark/benchmark.h>

#include <string>

#include "recur/base/atomic_file.h"
#include "recur/logic/session.h"

namespace {

const std::string kShared = RECUR_SHARED_DIR;

void check_model(benchmark::State& state, const std::string& model, const std::string& props,
                 uint32_t grid) {
  recur::SourceFile m{model, recur::read_file(model)};
  recur::SourceFile p{"props", props};
  recur::logic::EngineOptions opts;
  opts.grid_resolution = grid;
  uint32_t states = 0;
  uint64_t transitions = 0;
  for (auto _ : state) {
    auto lm = recur::logic::load_model(m, "", opts);
    auto results = recur::logic::check_properties(lm, p, opts);
    benchmark::DoNotOptimize(results);
    states = lm.states();
    transitions = lm.transitions();
  }
  state.counters["states"] = states;
  state.counters["transitions"] = static_cast<double>(transitions);
}

void BM_Consensus4(benchmark::State& s) {
  check_model(s, kShared + "/prism-corpus/functionality/verify/mdps/multi-general/consensus_multi4.nm",
              "Pmax=? [ F s1=4 & s2=4 & s3=4 ]", 10);
}
void BM_ReducedGrid(benchmark::State& s) {
  check_model(s, kShared + "/case-study/reduced.prism", "R{\"combined\"}min=? [ F t=T ]",
              static_cast<uint32_t>(s.range(0)));
}
void BM_TwoRobotsG1(benchmark::State& s) {
  check_model(s, kShared + "/case-study/two_robots.prism", "R{\"combined\"}min=? [ F t=T ]", 1);
}

BENCHMARK(BM_Consensus4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReducedGrid)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TwoRobotsG1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
