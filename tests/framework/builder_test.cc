// DiagramBuilder: wiring checks with messages that name the culprits, nesting, Graphviz.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/gain.h"
#include "blocks/primitives/integrator.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"

namespace blocksim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

template <class F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(DiagramBuilder, UnconnectedInputIsNamed) {
  DiagramBuilder b("d");
  b.AddSystem<Gain>(2.0, 1, "lonely");
  EXPECT_THAT(ErrorOf([&] { b.Build(); }), AllOf(HasSubstr("lonely.u"), HasSubstr("neither connected")));
}

TEST(DiagramBuilder, ASystemJoinsOneBuilderInItsLife) {
  auto gain = std::make_shared<Gain>(2.0, 1, "g");
  DiagramBuilder first("first");
  first.AddSystem(gain);
  DiagramBuilder second("second");
  EXPECT_THAT([&] { second.AddSystem(gain); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("second"), HasSubstr("'g'"), HasSubstr("already added"))));
}

TEST(Diagram, ASubsystemThatOutlivesItsDiagramForgetsIt) {
  auto gain = std::make_shared<Gain>(2.0, 1, "g");
  {
    DiagramBuilder b("outer");
    b.AddSystem(gain);
    b.ExportInput(gain->get_input_port("u"));
    auto d = b.Build();
    EXPECT_EQ(gain->path(), "outer/g");
    EXPECT_EQ(gain->parent(), d.get());
  }
  EXPECT_EQ(gain->parent(), nullptr);
  EXPECT_EQ(gain->path(), "g");
}

TEST(DiagramBuilder, SizeMismatchNamesBothPortsAndSizes) {
  DiagramBuilder b("d");
  auto& src = b.AddSystem<ConstantSource>(Vector::Ones(3), "src");
  auto& g = b.AddSystem<Gain>(2.0, 2, "g");
  EXPECT_THAT(ErrorOf([&] { b.Connect(src.get_output_port("y"), g.get_input_port("u")); }),
              AllOf(HasSubstr("src.y (size 3)"), HasSubstr("g.u (size 2)")));
}

TEST(DiagramBuilder, DuplicateNamesRejected) {
  DiagramBuilder b("d");
  b.AddSystem<ConstantSource>(Vector::Ones(1), "twin");
  b.AddSystem<ConstantSource>(Vector::Ones(1), "twin");
  EXPECT_THAT(ErrorOf([&] { b.Build(); }), HasSubstr("two systems are named 'twin'"));
}

TEST(DiagramBuilder, ForeignPortRejected) {
  DiagramBuilder b("d");
  Gain outsider(1.0, 1, "outsider");
  auto& g = b.AddSystem<Gain>(1.0, 1, "g");
  EXPECT_THAT(ErrorOf([&] { b.Connect(outsider.get_output_port("y"), g.get_input_port("u")); }),
              AllOf(HasSubstr("outsider"), HasSubstr("not added to this builder")));
}

TEST(DiagramBuilder, InputConnectedTwiceRejected) {
  DiagramBuilder b("d");
  auto& a = b.AddSystem<ConstantSource>(Vector::Ones(1), "a");
  auto& c = b.AddSystem<ConstantSource>(Vector::Ones(1), "c");
  auto& g = b.AddSystem<Gain>(1.0, 1, "g");
  b.Connect(a.get_output_port("y"), g.get_input_port("u"));
  EXPECT_THAT(ErrorOf([&] { b.Connect(c.get_output_port("y"), g.get_input_port("u")); }),
              AllOf(HasSubstr("g.u is already connected to a.y"), HasSubstr("c.y")));
}

TEST(DiagramBuilder, UnknownPortNameListsValidOnes) {
  Adder adder({1, -1}, 1, "sum");
  EXPECT_THAT(ErrorOf([&] { adder.get_input_port("x"); }),
              AllOf(HasSubstr("sum"), HasSubstr("'x'"), HasSubstr("u0, u1")));
}

TEST(DiagramBuilder, AlgebraicLoopListsEveryBlockOfTheLoop) {
  DiagramBuilder b("d");
  auto& src = b.AddSystem<ConstantSource>(Vector::Ones(1), "src");
  auto& sum = b.AddSystem<Adder>(std::vector<double>{1, 1}, 1, "sum");
  auto& g1 = b.AddSystem<Gain>(0.5, 1, "g1");
  auto& g2 = b.AddSystem<Gain>(0.5, 1, "g2");
  b.Connect(src.get_output_port("y"), sum.get_input_port("u0"));
  b.Connect(sum.get_output_port("y"), g1.get_input_port("u"));
  b.Connect(g1.get_output_port("y"), g2.get_input_port("u"));
  b.Connect(g2.get_output_port("y"), sum.get_input_port("u1"));
  const std::string msg = ErrorOf([&] { b.Build(); });
  EXPECT_THAT(msg, AllOf(HasSubstr("algebraic loop"), HasSubstr("sum.u1"), HasSubstr("g1.u"),
                         HasSubstr("g2.u"), HasSubstr("g2.y"), HasSubstr("sum.y")));
  EXPECT_THAT(msg, ::testing::Not(HasSubstr("src")));
}

TEST(DiagramBuilder, LoopThroughStateIsNotAlgebraic) {
  DiagramBuilder b("d");
  auto& x = b.AddSystem<Integrator>(Vector::Ones(1), "x");
  auto& k = b.AddSystem<Gain>(-1.0, 1, "k");
  b.Connect(x.get_output_port("y"), k.get_input_port("u"));
  b.Connect(k.get_output_port("y"), x.get_input_port("u"));
  EXPECT_NO_THROW(b.Build());
}

std::unique_ptr<Diagram> MakeGainPair(const std::string& name) {
  DiagramBuilder b(name);
  auto& g1 = b.AddSystem<Gain>(2.0, 1, "g1");
  auto& g2 = b.AddSystem<Gain>(3.0, 1, "g2");
  b.Connect(g1.get_output_port("y"), g2.get_input_port("u"));
  b.ExportInput(g1.get_input_port("u"), "in");
  b.ExportOutput(g2.get_output_port("y"), "out");
  return b.Build();
}

TEST(DiagramBuilder, AlgebraicLoopThroughSubdiagramDetected) {
  DiagramBuilder b("outer");
  auto& inner = b.AddSystem(MakeGainPair("inner"));
  auto& sum = b.AddSystem<Adder>(std::vector<double>{1, 1}, 1, "sum");
  auto& src = b.AddSystem<ConstantSource>(Vector::Ones(1), "src");
  b.Connect(src.get_output_port("y"), sum.get_input_port("u0"));
  b.Connect(sum.get_output_port("y"), inner.get_input_port("in"));
  b.Connect(inner.get_output_port("out"), sum.get_input_port("u1"));
  EXPECT_THAT(ErrorOf([&] { b.Build(); }),
              AllOf(HasSubstr("algebraic loop"), HasSubstr("outer/inner/g1.u"), HasSubstr("outer/inner/g2.y")));
}

TEST(Diagram, ExportedPortsEvaluateThroughNesting) {
  DiagramBuilder b("outer");
  auto& inner = b.AddSystem(MakeGainPair("inner"));
  b.ExportInput(inner.get_input_port("in"), "u");
  b.ExportOutput(inner.get_output_port("out"), "y");
  auto d = b.Build();
  auto ctx = d->CreateDefaultContext();
  ctx->FixInputPort(0, Vector::Constant(1, 1.5));
  EXPECT_DOUBLE_EQ(d->EvalOutput(*ctx, "y")[0], 1.5 * 2.0 * 3.0);
}

TEST(Diagram, UnfixedTopLevelInputIsNamedOnEvaluation) {
  auto d = MakeGainPair("pair");
  auto ctx = d->CreateDefaultContext();
  EXPECT_THAT(ErrorOf([&] { d->EvalOutput(*ctx, "out"); }),
              AllOf(HasSubstr("pair.in"), HasSubstr("neither connected nor fixed")));
}

TEST(Diagram, GraphvizNamesEveryBlockAndDrawsClusters) {
  DiagramBuilder b("outer");
  auto& inner = b.AddSystem(MakeGainPair("inner"));
  auto& src = b.AddSystem<ConstantSource>(Vector::Ones(1), "source");
  b.Connect(src.get_output_port("y"), inner.get_input_port("in"));
  b.ExportOutput(inner.get_output_port("out"), "y");
  auto d = b.Build();
  const std::string dot = d->GetGraphvizString();
  EXPECT_THAT(dot, AllOf(HasSubstr("digraph"), HasSubstr("subgraph cluster_0"), HasSubstr("inner"),
                         HasSubstr("g1"), HasSubstr("g2"), HasSubstr("source"), HasSubstr("->")));
  // 3 wires inside (source->g1, g1->g2) plus g2 -> the exported output.
  std::size_t edges = 0;
  for (std::size_t at = dot.find("->"); at != std::string::npos; at = dot.find("->", at + 2)) ++edges;
  EXPECT_EQ(edges, 3u);
}

// A hook must be a method of the block itself: one of another block class is refused when it is
// declared, naming the block and what was declared (calling it would be undefined behaviour).
class Lender final : public LeafSystem {
 public:
  Lender() : LeafSystem("lender") {}
  void Calc(const LeafContext&, VectorRef y) const { y.setZero(); }
};
class Borrower final : public LeafSystem {
 public:
  enum class What { kOutput, kCache, kUpdate };
  explicit Borrower(What what) : LeafSystem("borrower") {
    if (what == What::kOutput) DeclareOutputPort("y", 1, &Lender::Calc, DirectFeedthrough::None());
    if (what == What::kCache) DeclareCacheEntry(1, &Lender::Calc);
    if (what == What::kUpdate) {
      DeclareDiscreteState(Vector::Zero(1));
      DeclarePeriodicDiscreteUpdate(1e-3, 0.0, &Lender::Calc);
    }
  }
};

TEST(LeafSystem, HooksOfAnotherBlockClassAreRefusedWhenDeclared) {
  EXPECT_THAT([] { Borrower b(Borrower::What::kOutput); },
              ::testing::ThrowsMessage<std::invalid_argument>(AllOf(
                  HasSubstr("borrower: output port 'y'"), HasSubstr("belongs to another class"))));
  EXPECT_THAT(
      [] { Borrower b(Borrower::What::kCache); },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("borrower: a cache entry")));
  EXPECT_THAT([] { Borrower b(Borrower::What::kUpdate); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("borrower: a periodic discrete update")));
  EXPECT_NO_THROW(Lender{});
}

// A block whose ports and states change after it joined a diagram, or after a context was made
// from it, would no longer match the compiled program: each declaration is refused then.
class Late final : public LeafSystem {
 public:
  Late() : LeafSystem("late") { DeclareOutputPort("y", 1, &Late::Calc, DirectFeedthrough::None()); }
  void Calc(const LeafContext&, VectorRef y) const { y.setZero(); }
  void AddInput() { DeclareInputPort("u", 1); }
  void AddState() { DeclareDiscreteState(Vector::Zero(1)); }
};

TEST(LeafSystem, NothingIsDeclaredAfterTheBlockJoinedADiagramOrMadeAContext) {
  DiagramBuilder builder("d");
  Late& late = builder.AddSystem(std::make_unique<Late>());
  builder.ExportOutput(late.get_output_port("y"), "y");
  auto d = builder.Build();
  EXPECT_THAT([&] { late.AddInput(); },
              ::testing::ThrowsMessage<std::logic_error>(
                  HasSubstr("d/late: input port 'u' declared after the system joined a diagram")));
  Late alone;
  alone.CreateDefaultContext();
  EXPECT_THAT([&] { alone.AddState(); },
              ::testing::ThrowsMessage<std::logic_error>(
                  HasSubstr("late: discrete state declared after the system made a context")));
}

// A compile-time input index is checked against the declaration order when it is declared.
class FixedIndexBlock final : public LeafSystem {
 public:
  explicit FixedIndexBlock(int index) : LeafSystem("fixed") {
    DeclareInputPortAt(0, "a", 1);
    DeclareInputPortAt(index, "b", 1);
  }
};

TEST(Builder, AnInputDeclaredAtTheWrongIndexIsNamed) {
  EXPECT_NO_THROW(FixedIndexBlock(1));
  EXPECT_THAT([] { FixedIndexBlock(0); },
              ::testing::ThrowsMessage<std::logic_error>(
                  ::testing::HasSubstr("fixed: input port 'b' got index 1, declared for 0")));
}

}  // namespace
}  // namespace blocksim
