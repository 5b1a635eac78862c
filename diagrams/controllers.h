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
// Every variant has the same ports, in this order, for n = params.num_joints() joints:
//   inputs:  ControllerInputNames(): qd, qd_dot, q, qdot, i   [n each]
//   outputs: V [n] (terminal voltage, to a ZOH), chi [n], friction_hat [n] (T̂f), the
//            estimates of EstimateOutputs() [n each] and W2 [49 n] (joint 1's 49 weights, then
//            joint 2's, …). Estimates a variant does not adapt are constant at their initial
//            values.
#include <memory>
#include <string>
#include <vector>

#include "diagrams/controller_params.h"
#include "framework/diagram.h"

namespace blocksim {

enum class Variant { kAfDsc, kAfDsmc, kAfDsmcD, kAfDsmcDf, kAfDscDf };

/// The features of CONTROL.md 4 a variant wires in (the table above).
struct VariantFeatures {
  bool sliding_surface;    // γ, K2: χ = S3 − γ1 S1 − γ2 S2 (else χ = S3, s = S2)
  bool deadzone_inverse;   // the deadzone inverse and its m̂, B̂ laws
  bool friction_observer;  // the friction observer and its σ̂, θ̂ laws
};
struct VariantInfo {
  Variant variant;
  const char* name;  // "AF_DSMC_DF"
  VariantFeatures features;
};
/// The one list of the variants: names, parsing, help texts, the Python enum and the builder
/// read it.
const std::vector<VariantInfo>& VariantTable();
/// The variants' names, in the table's order (for parsing, messages and bindings).
const NameTable<Variant>& VariantNames();
const std::vector<Variant>& AllVariants();
std::string VariantName(Variant variant);  // "AF_DSC", ...
/// The variant named `name`; an unknown name throws listing the valid ones.
Variant ParseVariant(const std::string& name);

/// The controller diagram of `variant` (named as it), for params.num_joints() joints.
std::unique_ptr<Diagram> MakeController(Variant variant, const ControllerParams& params);

/// The controller's inputs, in port order.
const std::vector<std::string>& ControllerInputNames();

/// A per-joint estimate output: its port, its law in ControllerParams::laws, and the feature
/// that adapts it (none: every variant adapts it).
enum class AdaptedBy { kEveryVariant, kFrictionObserver, kDeadzoneInverse };
struct EstimateOutput {
  const char* port;
  EstimateLaw EstimateLaws::*law;
  AdaptedBy adapted_by;
};
/// The per-joint estimates, in port order after V, chi, friction_hat (W2 follows them).
const std::vector<EstimateOutput>& EstimateOutputs();
/// EstimateOutputs()' ports, then "W2".
const std::vector<std::string>& EstimateOutputNames();

}  // namespace blocksim
