#pragma once
/// \file synergy.hpp
/// Postural synergies by principal component analysis (METHOD.md section 9, Paper III eqs 1–2).
///
/// Input-agnostic: a SynergyInput is an N × n matrix Q whose rows are time samples stacked over
/// subjects (normally 101 per subject) and whose columns are the n DOFs — the six cable
/// extensions Δl/H (default), the six joint flexion angles or the six segment elevation angles.
/// The same code serves the GUI (re-run on every drag of a cable point) and the CLI.
///
/// Conventions (fixed here, tested in tests/engine/test_synergy.cpp):
/// - Columns are standardized with their mean μ_j and *sample* SD σ_j (divisor N − 1);
///   R = ZᵀZ / (N − 1) is the correlation matrix, so Σ λ = n.
/// - Eigenvalues in descending order; eigenvectors are the columns of E (n × n, orthonormal).
///   In the thesis' notation e_kj (component j of eigenvector k) = E(j, k).
/// - Sign: each eigenvector is flipped so that its largest-magnitude component is positive
///   (on a tie within 1e-12 the lowest DOF index decides). Scores follow: PC = Z E.
/// - VAF_k = λ_k / Σ λ; cumulative VAF for n* = 1..n.
/// - Reconstruction with n* components: Ẑ = PC[:, 1..n*] E[:, 1..n*]ᵀ, Q̂ = Ẑ ∘ σ + μ.
///   R²_j = 1 − Σ(Q − Q̂)² / Σ(Q − μ)², RMSE_j = √(mean (Q − Q̂)²) in the units of Q.
/// - Bad input (fewer than n + 1 rows, a non-finite value, a constant column) throws
///   exo::InputError naming the DOF, the row and, per subject, the subject.
///
/// Thread contract: free functions and value types. A SynergyAnalyzer owns a workspace; one
/// analyzer per thread. Results are plain values, read-only once returned.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace exo {

/// Which family of variables Q holds.
enum class SynergyVariables { CableExtensions, JointAngles, SegmentAngles, Other };
const char* synergyVariablesName(SynergyVariables v);  ///< "cables", "joints", "segments"

/// What one DOF (column of Q) is. joint: 0 hip, 1 knee, 2 ankle (exo::Joint); side: 0 right,
/// 1 left (exo::Side); −1 when the column is not a leg joint (e.g. an arbitrary variable).
struct SynergyDof {
  std::string name;  ///< "hip R", "knee L", ...
  int joint = -1;
  int side = -1;
};

/// The matrix the PCA runs on plus what the pulley stage needs to turn it into hardware.
struct SynergyInput {
  SynergyVariables variables = SynergyVariables::Other;
  std::string description;       ///< e.g. "cable extensions Δl/H, default design, 10 subjects"
  std::vector<SynergyDof> dofs;  ///< n entries, one per column of Q
  /// N × n. Cable extensions: Δl/H (dimensionless, each subject's own height H); angles: rad.
  Eigen::MatrixXd Q;
  /// First row of each subject's block, ascending, subjectRowStart[0] = 0. Empty = one block.
  std::vector<int> subjectRowStart;
  std::vector<std::string> subjectIds;  ///< one per block (may be empty)
  std::vector<double> subjectHeights;   ///< m, one per block (may be empty)
  std::vector<double> strideDurations;  ///< s, one per block (may be empty)
  /// Optional N × n cable tensions (N, ≥ 0) on the same rows as Q (from the cable stage).
  Eigen::MatrixXd tension;
  /// True when Q is a length divided by the subject's height (cable extensions).
  bool heightNormalized = false;

  int rows() const { return static_cast<int>(Q.rows()); }
  int dofCount() const { return static_cast<int>(Q.cols()); }
  int subjectCount() const {
    return subjectRowStart.empty() ? 1 : static_cast<int>(subjectRowStart.size());
  }
  /// Row range [begin, end) of subject block s.
  int blockBegin(int s) const { return subjectRowStart.empty() ? 0 : subjectRowStart[s]; }
  int blockEnd(int s) const {
    return (subjectRowStart.empty() || s + 1 >= static_cast<int>(subjectRowStart.size()))
               ? rows()
               : subjectRowStart[s + 1];
  }
  /// Throws InputError if the block layout, names or side arrays are inconsistent.
  void validateLayout() const;
};

/// One PCA (pooled or one subject).
struct PcaResult {
  Eigen::VectorXd mean;           ///< μ_j, units of Q
  Eigen::VectorXd sd;             ///< σ_j (sample SD), units of Q
  Eigen::VectorXd eigenvalues;    ///< λ_k, descending, Σ = n
  Eigen::MatrixXd eigenvectors;   ///< E, n × n, column k = eigenvector k (sign convention above)
  Eigen::MatrixXd scores;         ///< PC = Z E, N × n (dimensionless)
  Eigen::VectorXd vaf;            ///< λ_k / Σλ
  Eigen::VectorXd cumulativeVaf;  ///< Σ_{i≤k} VAF_i; last entry = 1
};

/// Reconstruction of Q from the first n* components.
struct Reconstruction {
  int nstar = 0;
  Eigen::MatrixXd Qhat;  ///< N × n, units of Q
  Eigen::VectorXd rmse;  ///< per DOF, units of Q
  Eigen::VectorXd r2;    ///< per DOF, 1 − SSres/SStot
};

/// Where the data come from for error messages ("pooled", "subject 29").
struct PcaContext {
  std::string what = "pooled";
  std::vector<std::string> dofNames;  ///< names for messages (may be empty: "column j")
  int rowOffset = 0;                  ///< added to row numbers in messages
};

/// PCA of the rows of Q (METHOD.md section 9). `out` is reused: matrices are only reallocated
/// when the size changes. Throws InputError on too few rows, non-finite values or a constant
/// column (named in the message).
void computePca(const Eigen::Ref<const Eigen::MatrixXd>& Q, PcaResult& out,
                const PcaContext& context = {});
PcaResult computePca(const Eigen::Ref<const Eigen::MatrixXd>& Q, const PcaContext& context = {});

/// Reconstruction with n* components (1 ≤ n* ≤ n) of the data the PCA was computed on.
void reconstruct(const PcaResult& pca, const Eigen::Ref<const Eigen::MatrixXd>& Q, int nstar,
                 Reconstruction& out);
Reconstruction reconstruct(const PcaResult& pca, const Eigen::Ref<const Eigen::MatrixXd>& Q,
                           int nstar);

/// Mean ± SD (sample, across subjects) of a per-subject quantity per n*.
struct SubjectSummary {
  Eigen::VectorXd mean;
  Eigen::VectorXd sd;  ///< 0 when there is only one subject
};

/// Options of a full synergy analysis.
struct SynergyOptions {
  int nstar = 1;           ///< components kept for the reconstruction (1..n)
  bool perSubject = true;  ///< also run one PCA per subject block
};

/// Everything the synergy stage reports for one input.
struct SynergyResult {
  SynergyVariables variables = SynergyVariables::Other;
  std::vector<SynergyDof> dofs;
  PcaResult pooled;
  Reconstruction reconstruction;        ///< pooled, with options.nstar
  std::vector<PcaResult> subjects;      ///< one per block when options.perSubject
  SubjectSummary subjectCumulativeVaf;  ///< Paper III Fig. 8
  SubjectSummary subjectVaf;
  std::vector<std::string> warnings;
};

/// Runs the pooled PCA, the reconstruction and (optionally) the per-subject PCAs, reusing its
/// buffers between calls. One analyzer per thread.
class SynergyAnalyzer {
 public:
  /// The returned reference stays valid until the next run().
  const SynergyResult& run(const SynergyInput& input, const SynergyOptions& options);
  const SynergyResult& result() const { return result_; }

 private:
  SynergyResult result_;
};

/// Convenience: a fresh analysis.
SynergyResult analyzeSynergies(const SynergyInput& input, const SynergyOptions& options);

// ---- Building the input from the other stages ------------------------------------------

struct Kinematics;
struct CableResult;
struct CablePopulation;

/// One subject's kinematics and the analysed window for angle synergies.
struct SynergySubjectKinematics {
  std::string id;
  double height = 0;                       ///< m (kept for the pulley stage; angles are not
                                           ///< normalized)
  const Kinematics* kinematics = nullptr;  ///< not owned; must outlive the call
  double windowStart = 0;                  ///< s, normally the right initial contact
  double windowEnd = 0;                    ///< s, the next right initial contact
};

/// Joint flexion angles (Z of the Z-X-Y Cardan sequence: hip, knee, ankle × right, left) or
/// segment elevation angles (thigh, shank, foot × right, left), rad, sampled at kCycleSamples
/// instants of each subject's window (both legs at the same instants, linear interpolation
/// between frames). Throws InputError naming the subject when the window leaves the trial or a
/// sampled angle is not finite.
SynergyInput angleSynergyInput(const std::vector<SynergySubjectKinematics>& subjects,
                               SynergyVariables which);

/// The six cable extensions Δl/H (hip, knee, ankle × right, left; each referenced to its own
/// leg's initial contact as the design says) and tensions of a cable result, one block of
/// kCycleSamples rows per subject. Stride durations come from `population` when given.
/// Throws InputError naming the missing subsystem when a joint × leg cable is absent/disabled.
SynergyInput cableSynergyInput(const CableResult& cables, const CablePopulation* population);

struct PopulationResult;
struct SubjectResult;

/// What the synergy stage takes from a computed population: a cable population (one right
/// stride per subject — the first that passed the dynamics checks — the left leg on the same
/// instants, internal flexion moments per frame for the tensions) and the same windows for the
/// angle synergies. Subjects without a result or a usable right stride are skipped with a note.
struct SynergyPopulation {
  std::shared_ptr<const CablePopulation> cables;
  std::vector<SynergySubjectKinematics> kinematics;
  std::vector<std::shared_ptr<const SubjectResult>> keep;  ///< owners of the kinematics
  std::vector<std::string> notes;
};
/// Throws InputError when no subject is usable.
SynergyPopulation synergyPopulation(const PopulationResult& population);

/// Fixed-width text table of cumulative VAF (%) per n*: pooled, then per-subject mean ± SD.
std::string formatVafTable(const SynergyResult& result);

}  // namespace exo
