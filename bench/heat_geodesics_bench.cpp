// Heat-method geodesic distance: precompute (factorisations) and query cost on icospheres of 10k / 40k / 160k
// vertices and on the default generated body (closed) and its full-suit garment domain (open: the heat step is
// solved twice, Neumann and Dirichlet), alongside one back-substitution pair (heat + Poisson) of the same factors:
// the floor a query can approach; point queries from 1, 20, 200 and 1000 random face points, and an exemplar's curve
// segments on the domain. The point queries and the pair also run on the shared GarmentCode male body (23,752 vertices,
// closed: the mesh of issue 11's comparison with geometry-central) when ../shared/bodies holds it (else skipped).
// Run in Release: build/<dir>/bench/heat_geodesics_bench
#include "core/anatomy/body_generator.h"
#include "core/design/exemplars.h"
#include "core/geodesic/heat_geodesics.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/primitives.h"

#include <benchmark/benchmark.h>

#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>

using namespace stylevo;

namespace {

// Test bodies built once per process (benchmark fixtures would rebuild them per run).
struct Subject {
  std::unique_ptr<Body> owned;
  const Body* body = nullptr;
  std::unique_ptr<HeatGeodesicSolver> solver;
  SurfacePolyline curve; // a closed loop across the middle of the body
};

// The zero set of s over the faces (segments between edge crossings).
SurfacePolyline levelSet(const Body& body, const std::function<double(const Eigen::Vector3d&)>& s) {
  SurfacePolyline out;
  for (int f = 0; f < body.numFaces(); ++f) {
    double v[3];
    for (int k = 0; k < 3; ++k) v[k] = s(body.corner(f, k));
    FaceSegment seg;
    seg.face = f;
    int m = 0;
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      if ((v[k] < 0) == (v[j] < 0)) continue;
      const double t = v[k] / (v[k] - v[j]);
      Eigen::Vector3d b = Eigen::Vector3d::Zero();
      b(k) = 1.0 - t;
      b(j) = t;
      (m++ == 0 ? seg.a : seg.b) = b;
    }
    if (m == 2) out.push_back(seg);
  }
  return out;
}

// The default generated body, or nullptr (with the reason) when the generator fails.
const DefaultBody* defaultBody(std::string* why) {
  static std::string error;
  static const std::unique_ptr<DefaultBody> body = []() -> std::unique_ptr<DefaultBody> {
    try {
      return std::make_unique<DefaultBody>(makeDefaultBody());
    } catch (const std::exception& e) {
      error = e.what();
      return nullptr;
    }
  }();
  if (why) *why = error;
  return body.get();
}

// The shared GarmentCode male body, or nullptr (with the reason) when ../shared/bodies does not hold it.
const Body* sharedBody(std::string* why) {
  static std::string error;
  static const std::unique_ptr<Body> body = []() -> std::unique_ptr<Body> {
    const std::string path = std::string(STYLEVO_SHARED_BODIES_DIR) + "/garmentcode_mean_male.obj";
    if (!std::ifstream(path).good()) {
      error = path + " absent";
      return nullptr;
    }
    try {
      return std::make_unique<Body>(loadBody(path).body);
    } catch (const std::exception& e) {
      error = e.what();
      return nullptr;
    }
  }();
  if (why) *why = error;
  return body.get();
}

// 0..2: icosphere subdivisions 5..7; 3: default body; 4: its garment domain; 5: the shared male body. nullptr (with
// the reason) when the default or the shared body cannot be had.
Subject* subject(int which, std::string* why = nullptr) {
  static std::map<int, std::unique_ptr<Subject>> cache;
  auto& s = cache[which];
  if (s) return s.get();
  const DefaultBody* def = nullptr;
  const Body* shared = nullptr;
  if ((which == 3 || which == 4) && !(def = defaultBody(why))) return nullptr;
  if (which == 5 && !(shared = sharedBody(why))) return nullptr;
  s = std::make_unique<Subject>();
  if (which <= 2) {
    s->owned = std::make_unique<Body>(makeIcosphere(20.0, 5 + which));
    s->body = s->owned.get();
  } else if (which == 5) {
    s->body = shared;
  } else {
    s->body = which == 3 ? &def->body : &def->domain.surface;
  }
  s->solver = std::make_unique<HeatGeodesicSolver>(*s->body);
  const Eigen::Vector3d lo = s->body->bboxMin(), hi = s->body->bboxMax();
  const double mid = 0.5 * (lo(1) + hi(1)) + 0.0137 * (hi(1) - lo(1));
  s->curve = levelSet(*s->body, [&](const Eigen::Vector3d& x) { return x(1) - mid; });
  return s.get();
}

// The subject of a benchmark, or nullptr after marking the benchmark skipped.
Subject* subjectOrSkip(benchmark::State& state) {
  std::string why;
  Subject* s = subject(static_cast<int>(state.range(0)), &why);
  if (!s) state.SkipWithError(("body unavailable: " + why).c_str());
  return s;
}

void setLabel(benchmark::State& state, const Body& body) {
  state.counters["vertices"] = body.numVertices();
  state.counters["faces"] = body.numFaces();
}

void BM_Precompute(benchmark::State& state) {
  Subject* s = subjectOrSkip(state);
  if (!s) return;
  const Body& body = *s->body;
  for (auto _ : state) {
    HeatGeodesicSolver solver(body);
    benchmark::DoNotOptimize(&solver);
  }
  setLabel(state, body);
}

// The same on one thread: its CPU time is the whole precompute's (BM_Precompute's CPU column counts only the thread
// factoring L while the heat operator is factored on a second one).
void BM_PrecomputeOneThread(benchmark::State& state) {
  Subject* s = subjectOrSkip(state);
  if (!s) return;
  HeatGeodesicOptions options;
  options.parallelFactorisation = false;
  for (auto _ : state) {
    HeatGeodesicSolver solver(*s->body, options);
    benchmark::DoNotOptimize(&solver);
  }
  setLabel(state, *s->body);
}

void BM_QueryPoint(benchmark::State& state) {
  Subject* sp = subjectOrSkip(state);
  if (!sp) return;
  Subject& s = *sp;
  const std::vector<SurfacePoint> src = {s.body->vertexPoint(s.body->numVertices() / 3)};
  for (auto _ : state) {
    Eigen::VectorXd d = s.solver->distance(src);
    benchmark::DoNotOptimize(d.data());
  }
  setLabel(state, *s.body);
}

void BM_QueryCurve(benchmark::State& state) {
  Subject* sp = subjectOrSkip(state);
  if (!sp) return;
  Subject& s = *sp;
  for (auto _ : state) {
    Eigen::VectorXd d = s.solver->distance(s.curve);
    benchmark::DoNotOptimize(d.data());
  }
  setLabel(state, *s.body);
  state.counters["segments"] = static_cast<double>(s.curve.size());
}

// One heat and one Poisson back-substitution of the solver's own factors.
void BM_BackSubstitutionPair(benchmark::State& state) {
  Subject* sp = subjectOrSkip(state);
  if (!sp) return;
  Subject& s = *sp;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd rhs(s.body->numVertices());
  for (int i = 0; i < rhs.size(); ++i) rhs(i) = u(rng);
  for (auto _ : state) {
    Eigen::VectorXd heat = s.solver->solveHeat(rhs);
    Eigen::VectorXd phi = s.solver->solvePoisson(heat);
    benchmark::DoNotOptimize(phi.data());
  }
  setLabel(state, *s.body);
}

// N random face points (the same for every run: seeded) as sources on the default body (subject 3) or the shared
// male body (subject 5), next to BM_BackSubstitutionPair of that subject: the query's cost over its floor is the
// per-source work.
void BM_QueryRandomPoints(benchmark::State& state) {
  Subject* sp = subjectOrSkip(state);
  if (!sp) return;
  const Body& body = *sp->body;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> face(0, body.numFaces() - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<SurfacePoint> src;
  for (int i = 0; i < state.range(1); ++i) {
    double a = u(rng), b = u(rng);
    if (a + b > 1.0) {
      a = 1.0 - a;
      b = 1.0 - b;
    }
    src.emplace_back(face(rng), Eigen::Vector3d(1.0 - a - b, a, b));
  }
  for (auto _ : state) {
    Eigen::VectorXd d = sp->solver->distance(src);
    benchmark::DoNotOptimize(d.data());
  }
  state.counters["sources"] = static_cast<double>(src.size());
  setLabel(state, body);
}

// An exemplar's curve segments (raglan, about 1000) on the default body's garment domain with the design-field
// options (Neumann heat step only: one heat and one Poisson back-substitution), next to that solver's pair.
struct DesignSubject {
  std::unique_ptr<HeatGeodesicSolver> solver;
  SurfacePolyline segments;
};
DesignSubject* designSubject(std::string* why) {
  static std::unique_ptr<DesignSubject> s;
  if (s) return s.get();
  const DefaultBody* def = defaultBody(why);
  if (!def) return nullptr;
  s = std::make_unique<DesignSubject>();
  HeatGeodesicOptions o;
  o.averageBoundaryConditions = false;
  s->solver = std::make_unique<HeatGeodesicSolver>(def->domain.surface, o);
  s->segments = makeExemplar(def->domain, "raglan").curves.allSegments();
  return s.get();
}

void BM_QueryExemplarSegments(benchmark::State& state) {
  std::string why;
  DesignSubject* s = designSubject(&why);
  if (!s) {
    state.SkipWithError(("default body unavailable: " + why).c_str());
    return;
  }
  for (auto _ : state) {
    Eigen::VectorXd d = s->solver->distance(s->segments);
    benchmark::DoNotOptimize(d.data());
  }
  state.counters["segments"] = static_cast<double>(s->segments.size());
}

void BM_ExemplarBackSubstitutionPair(benchmark::State& state) {
  std::string why;
  DesignSubject* s = designSubject(&why);
  if (!s) {
    state.SkipWithError(("default body unavailable: " + why).c_str());
    return;
  }
  Eigen::VectorXd rhs = Eigen::VectorXd::Ones(s->solver->body().numVertices());
  for (auto _ : state) {
    Eigen::VectorXd phi = s->solver->solvePoisson(s->solver->solveHeat(rhs));
    benchmark::DoNotOptimize(phi.data());
  }
}

void subjects(benchmark::internal::Benchmark* b) {
  for (int i = 0; i <= 4; ++i) b->Arg(i);
  b->ArgName("subject"); // 0,1,2: icosphere s=5,6,7; 3: default body; 4: its garment domain
  b->Unit(benchmark::kMillisecond);
}

} // namespace

BENCHMARK(BM_Precompute)->Apply(subjects);
BENCHMARK(BM_PrecomputeOneThread)->Apply(subjects);
BENCHMARK(BM_QueryPoint)->Apply(subjects);
BENCHMARK(BM_QueryCurve)->Apply(subjects);
BENCHMARK(BM_BackSubstitutionPair)->Apply(subjects)->Arg(5);
BENCHMARK(BM_QueryRandomPoints)
    ->ArgsProduct({{3, 5}, {1, 20, 200, 1000}})
    ->ArgNames({"subject", "sources"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QueryExemplarSegments)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExemplarBackSubstitutionPair)->Unit(benchmark::kMillisecond);
