// Symmetrisation (paper §4.3): the better half's field copied through the left<->right map, then regularised.
#include "core/evolve/symmetrize.h"

#include "core/design/design_io.h"
#include "core/design/exemplars.h"
#include "core/evolve/mutation.h"
#include "core/evolve/regularize.h"

#include <gtest/gtest.h>

#include <thread>

namespace stylevo {
namespace {

class SymmetrizeTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    ws_ = WorkSurface::build(BodySource::defaultBody());
    field_ = new DirectionField(ws_->solveField(ws_->defaultStrokes()));
    exemplars_ = new std::vector<Design>(makeExemplars(*ws_->domain()));
  }
  static void TearDownTestSuite() {
    delete field_;
    delete exemplars_;
    ws_.reset();
  }
  static const Design& exemplar(const std::string& name) {
    for (const Design& d : *exemplars_)
      if (d.name == name) return d;
    throw Error("no exemplar " + name);
  }
  // Value of f at the mirror of every vertex (the exact mirror vertex where there is one).
  static Eigen::VectorXd mirrored(const DesignField& f) {
    const Anatomy& a = ws_->surfaceAnatomy();
    Eigen::VectorXd m(f.size());
    for (int v = 0; v < f.size(); ++v) {
      const size_t i = static_cast<size_t>(v);
      if (i < a.mirrorVertex.size() && a.mirrorVertex[i] >= 0) {
        m[v] = f[a.mirrorVertex[i]];
      } else {
        m[v] = 0.0;
        for (int k = 0; k < 3; ++k) m[v] += a.mirror[i].bary[k] * f[ws_->surface().faces()(a.mirror[i].face, k)];
      }
    }
    return m;
  }
  struct Asymmetry {
    double meanAbs = 0.0;   // mean |f - f o mirror|
    double signFlips = 0.0; // fraction of vertices where f and f o mirror have other signs
    CurveDistance curves;   // mirror distance of the curves
  };
  static Asymmetry asymmetry(const Design& d) {
    const DesignField& f = *d.field;
    const Eigen::VectorXd m = mirrored(f);
    Asymmetry a;
    a.meanAbs = (f - m).cwiseAbs().mean();
    int flips = 0;
    for (int v = 0; v < f.size(); ++v) flips += (f[v] > 0.0) != (m[v] > 0.0);
    a.signFlips = static_cast<double>(flips) / static_cast<double>(f.size());
    a.curves = mirrorDistance(ws_->surface(), ws_->surfaceAnatomy().sagittalPlane, d.curves);
    return a;
  }
  static std::shared_ptr<const WorkSurface> ws_;
  static DirectionField* field_;
  static std::vector<Design>* exemplars_;
};
std::shared_ptr<const WorkSurface> SymmetrizeTest::ws_;
DirectionField* SymmetrizeTest::field_ = nullptr;
std::vector<Design>* SymmetrizeTest::exemplars_ = nullptr;

TEST_F(SymmetrizeTest, MirrorStepCopiesTheKeptHalfExactly) {
  const WorkSurface& ws = *ws_;
  const Anatomy& a = ws.surfaceAnatomy();
  ASSERT_EQ(a.mirrorVertex.size(), static_cast<size_t>(ws.surface().numVertices()));
  const DesignField d = ws.converter().toField(exemplar("diagonal_wrap").curves);
  for (bool keepLeft : {true, false}) {
    const DesignField s = mirrorHalf(ws, d, keepLeft);
    int exact = 0, copied = 0;
    for (int v = 0; v < d.size(); ++v) {
      const double side =
          a.sagittalPlane.head<3>().dot(ws.surface().positions().row(v).transpose()) + a.sagittalPlane(3);
      const bool kept = keepLeft ? side >= 0.0 : side <= 0.0;
      if (kept) {
        EXPECT_EQ(s[v], d[v]);
        continue;
      }
      ++copied;
      const int m = a.mirrorVertex[static_cast<size_t>(v)];
      if (m >= 0) {
        ++exact;
        EXPECT_EQ(s[v], d[m]);
        EXPECT_EQ(s[v], s[m]); // the mirror of a copied vertex is a kept one
      }
    }
    EXPECT_GT(copied, ws.surface().numVertices() / 3);
    EXPECT_GT(exact, copied * 9 / 10);
  }
}

TEST_F(SymmetrizeTest, ResultMapsOntoItselfWithinTheRoundTripTolerance) {
  const WorkSurface& ws = *ws_;
  // The tolerance: the asymmetry a symmetric exemplar keeps after one regularisation (round trip).
  Design reference;
  {
    const Regularized reg = regularize(ws, ws.converter().toField(exemplar("side_seams").curves));
    reference.curves = reg.curves;
    reference.field = reg.field;
  }
  const Asymmetry tol = asymmetry(reference);
  std::cout << "round-trip asymmetry of side_seams: mean |f - f o m| " << tol.meanAbs << ", sign flips "
            << tol.signFlips << ", curves mean " << tol.curves.mean << " max " << tol.curves.max << " cm\n";
  for (const char* name : {"diagonal_wrap", "spiral_legs", "princess_lines"}) {
    const Design& in = exemplar(name);
    const OperatorResult r = symmetrize(ws, in, *field_);
    ASSERT_TRUE(r.ok()) << name << ": " << r.rejection;
    const Asymmetry a = asymmetry(*r.design);
    Design inReg = in;
    inReg.field = ws.converter().toField(in.curves);
    const Asymmetry before = asymmetry(inReg);
    std::cout << name << ": " << r.description << "; asymmetry before: mean " << before.meanAbs << ", flips "
              << before.signFlips << ", curves " << before.curves.mean << "/" << before.curves.max
              << " cm; after: mean " << a.meanAbs << ", flips " << a.signFlips << ", curves " << a.curves.mean << "/"
              << a.curves.max << " cm\n";
    EXPECT_LE(a.meanAbs, 2.0 * tol.meanAbs + 0.02) << name;
    EXPECT_LE(a.signFlips, 2.0 * tol.signFlips + 0.002) << name;
    EXPECT_LE(a.curves.mean, 2.0 * tol.curves.mean + 0.1) << name;
  }
}

TEST_F(SymmetrizeTest, KeepsTheBetterHalfAndIsDeterministicAcrossThreads) {
  const WorkSurface& ws = *ws_;
  const std::vector<std::string> names = {"diagonal_wrap", "contrast_sides"};
  auto run = [&](const std::string& name) {
    const OperatorResult r = symmetrize(ws, exemplar(name), *field_);
    return r.ok() ? designToJson(*r.design, ws.surface()).dump() : "rejected: " + r.rejection;
  };
  std::vector<std::string> serial;
  for (const auto& n : names) serial.push_back(run(n));
  std::vector<std::string> threaded(names.size());
  std::vector<std::thread> threads;
  for (size_t i = 0; i < names.size(); ++i) threads.emplace_back([&, i] { threaded[i] = run(names[i]); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(threaded, serial);
  EXPECT_EQ(run(names[0]), serial[0]);

  const Design& in = exemplar("diagonal_wrap");
  const FitnessReport before = ws.score(*field_, in.curves);
  const OperatorResult better = symmetrize(ws, in, *field_);
  ASSERT_TRUE(better.ok());
  const bool left = before.leftF >= before.rightF;
  EXPECT_NE(better.description.find(left ? "keep=left" : "keep=right"), std::string::npos) << better.description;
  SymmetrizeOptions worse;
  worse.keep = left ? SymmetrySide::Right : SymmetrySide::Left;
  const OperatorResult w = symmetrize(ws, in, *field_, worse);
  ASSERT_TRUE(w.ok());
  const double fb = ws.score(*field_, better.design->curves).F, fw = ws.score(*field_, w.design->curves).F;
  std::cout << "diagonal_wrap: F " << before.F << " (left " << before.leftF << ", right " << before.rightF
            << "); keep better " << fb << ", keep worse " << fw << "\n";
  // Regularisation moves F by up to ~0.15 either way (symmetrize_slow_test: worst -0.156 against the input
  // regularised once), more than the halves of diagonal_wrap differ after mirroring (measured: better 3.33, worse
  // 3.37 with the 3 cm axis spacing and its four panels), so the choice itself is what is asserted exactly
  // (keep=left/right above).
  EXPECT_GE(fb, fw - 0.15);
  EXPECT_EQ(better.design->lineage.parents, std::vector<std::string>{"diagonal_wrap"});
  for (const OperatorStage& st : better.stages) std::cout << "  " << st.name << " " << st.seconds << " s\n";
}

} // namespace
} // namespace stylevo
