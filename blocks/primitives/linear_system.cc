#include "blocks/primitives/linear_system.h"

#include <stdexcept>

#include "blocks/primitives/sample_period.h"

namespace blocksim {

void StateSpace::Validate(const std::string& who) const {
  auto fail = [&](const std::string& what) { throw std::invalid_argument(who + ": " + what); };
  const auto n = A.rows(), m = B.cols(), p = C.rows();
  auto size = [](const Matrix& M) {
    return std::to_string(M.rows()) + "×" + std::to_string(M.cols());
  };
  if (A.cols() != n) fail("A is " + size(A) + ", must be square");
  if (B.rows() != n) fail("B is " + size(B) + ", must have A's " + std::to_string(n) + " rows");
  if (C.cols() != n) fail("C is " + size(C) + ", must have A's " + std::to_string(n) + " columns");
  if (D.rows() != p || D.cols() != m) {
    fail("D is " + size(D) + ", must be " + std::to_string(p) + "×" + std::to_string(m) +
         " (C's rows × B's columns)");
  }
  if (m == 0 || p == 0) fail("needs at least one input and one output");
  for (const auto& [name, M] :
       {std::pair{"A", &A}, std::pair{"B", &B}, std::pair{"C", &C}, std::pair{"D", &D}}) {
    if (!M->allFinite()) fail(std::string(name) + " is not finite");
  }
}

LinearSystem::LinearSystem(const StateSpace& ss, std::string name)
    : LeafSystem(std::move(name)), ss_(ss) {
  ss_.Validate(path());
  u_ = DeclareInputPort("u", static_cast<int>(ss_.B.cols())).index();
  DeclareOutputPort("y", static_cast<int>(ss_.C.rows()), &LinearSystem::CalcY,
                    ss_.HasFeedthrough() ? DirectFeedthrough::All() : DirectFeedthrough::None());
  if (ss_.A.rows() > 0) DeclareContinuousState(Vector::Zero(ss_.A.rows()));  // none: a pure gain
}

void LinearSystem::CalcY(const LeafContext& c, VectorRef y) const {
  y.noalias() = ss_.C * c.continuous_state();
  if (ss_.HasFeedthrough()) y.noalias() += ss_.D * c.input(u_);
}

void LinearSystem::DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const {
  xdot.noalias() = ss_.A * c.continuous_state();
  xdot.noalias() += ss_.B * c.input(u_);
}

DiscreteLinearSystem::DiscreteLinearSystem(const StateSpace& ss, double period_s, std::string name)
    : LeafSystem(std::move(name)), ss_(ss) {
  ss_.Validate(path());
  if (const std::string problem = SamplePeriodProblem(period_s); !problem.empty())
    ThrowInvalid(problem);
  u_ = DeclareInputPort("u", static_cast<int>(ss_.B.cols())).index();
  DeclareOutputPort("y", static_cast<int>(ss_.C.rows()), &DiscreteLinearSystem::CalcY,
                    ss_.HasFeedthrough() ? DirectFeedthrough::All() : DirectFeedthrough::None(),
                    ReadsTimeOrState::kNo);
  if (ss_.A.rows() > 0) {  // none: a pure gain
    DeclareDiscreteState(Vector::Zero(ss_.A.rows()));
    DeclarePeriodicDiscreteUpdate(period_s, 0.0, &DiscreteLinearSystem::Step);
  }
}

void DiscreteLinearSystem::CalcY(const LeafContext& c, VectorRef y) const {
  y.noalias() = ss_.C * c.discrete_state();
  if (ss_.HasFeedthrough()) y.noalias() += ss_.D * c.input(u_);
}

void DiscreteLinearSystem::Step(const LeafContext& c, VectorRef next) const {
  next.noalias() = ss_.A * c.discrete_state();
  next.noalias() += ss_.B * c.input(u_);
}

}  // namespace blocksim
