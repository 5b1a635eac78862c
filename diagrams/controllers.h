#pragma once
// The five controller variants of CONTROL.md 5, each a diagram wired from the control blocks.
// They differ in which blocks are wired in, never by a flag inside a block:
//
//   variant      sliding surface (γ, K2)   deadzone inverse + m̂, B̂   friction observer + σ̂, θ̂
//   AF_DSC       no (χ = S3, s = S2)       no                        no
//   AF_DSMC      yes                       no                        no
//   AF_DSMC_D    yes                       yes                       no
//   AF_DSMC_DF   yes                       yes                       yes
//   AF_DSC_DF    no                        yes                       yes
//
// Every variant has the same ports, for n = params.num_joints() joints:
//   inputs:  qd, qd_dot, q, qdot, i   [n each]
//   outputs: V [n] (terminal voltage, to a ZOH), chi [n], friction_hat [n] (T̂f), and the
//            estimates rho2, rho3, sigma0, sigma1, sigma2, theta, B_right, B_left, m_right,
//            m_left [n each] and W2 [49 n] (joint 1's 49 weights, then joint 2's, …). Estimates
//            a variant does not adapt are constant at their initial values.
#include <memory>
#include <string>
#include <vector>

#include "diagrams/controller_params.h"
#include "framework/diagram.h"

namespace blocksim {

enum class Variant { kAfDsc, kAfDsmc, kAfDsmcD, kAfDsmcDf, kAfDscDf };

const std::vector<Variant>& AllVariants();
std::string VariantName(Variant variant);  // "AF_DSC", ...
/// The variant named `name`; an unknown name throws listing the valid ones.
Variant ParseVariant(const std::string& name);

std::unique_ptr<Diagram> MakeAfDsc(const ControllerParams& params);
std::unique_ptr<Diagram> MakeAfDsmc(const ControllerParams& params);
std::unique_ptr<Diagram> MakeAfDsmcD(const ControllerParams& params);
std::unique_ptr<Diagram> MakeAfDsmcDf(const ControllerParams& params);
std::unique_ptr<Diagram> MakeAfDscDf(const ControllerParams& params);
/// Dispatches to the builder of `variant`.
std::unique_ptr<Diagram> MakeController(Variant variant, const ControllerParams& params);

/// The names of the estimate outputs, in port order after V, chi, friction_hat.
const std::vector<std::string>& EstimateOutputNames();

}  // namespace blocksim
