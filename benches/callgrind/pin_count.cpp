// Pinocchio's side of the instruction-count comparison (benches/callgrind.sh):
// builds the model dumped by ../shared/tools/pinocchio-bench/dump_model.py,
// draws 256 random states, then makes exactly CALLS calls of one algorithm.
// usage: pin_count MODEL.txt KERNEL CALLS
//        (KERNEL: rnea crba aba jacobians fk rnea_derivatives aba_derivatives)
#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>
using namespace pinocchio;

static JointIndex add_joint(Model &model, int parent, const std::string &kind, const Eigen::Vector3d &axis,
                            const SE3 &placement, const std::string &name) {
  if (kind == "JointModelFreeFlyer") return model.addJoint(parent, JointModelFreeFlyer(), placement, name);
  if (kind == "JointModelRX") return model.addJoint(parent, JointModelRX(), placement, name);
  if (kind == "JointModelRY") return model.addJoint(parent, JointModelRY(), placement, name);
  if (kind == "JointModelRZ") return model.addJoint(parent, JointModelRZ(), placement, name);
  if (kind == "JointModelRUBX") return model.addJoint(parent, JointModelRUBX(), placement, name);
  if (kind == "JointModelRUBY") return model.addJoint(parent, JointModelRUBY(), placement, name);
  if (kind == "JointModelRUBZ") return model.addJoint(parent, JointModelRUBZ(), placement, name);
  if (kind == "JointModelPX") return model.addJoint(parent, JointModelPX(), placement, name);
  if (kind == "JointModelPY") return model.addJoint(parent, JointModelPY(), placement, name);
  if (kind == "JointModelPZ") return model.addJoint(parent, JointModelPZ(), placement, name);
  if (kind == "JointModelRevoluteUnaligned")
    return model.addJoint(parent, JointModelRevoluteUnaligned(axis), placement, name);
  if (kind == "JointModelRevoluteUnboundedUnaligned")
    return model.addJoint(parent, JointModelRevoluteUnboundedUnaligned(axis), placement, name);
  if (kind == "JointModelPrismaticUnaligned")
    return model.addJoint(parent, JointModelPrismaticUnaligned(axis), placement, name);
  std::cerr << "unsupported joint " << kind << "\n";
  std::exit(2);
}

int main(int argc, char **argv) {
  if (argc != 4) { std::cerr << "usage: pin_count MODEL.txt KERNEL CALLS\n"; return 2; }
  std::ifstream in(argv[1]);
  int count; in >> count;
  Model model;
  for (int j = 0; j < count; ++j) {
    int parent; std::string kind; Eigen::Vector3d axis, p, c; Eigen::Matrix3d R, I; double m;
    in >> parent >> kind >> axis[0] >> axis[1] >> axis[2];
    for (int a = 0; a < 9; ++a) in >> R(a / 3, a % 3);
    in >> p[0] >> p[1] >> p[2] >> m >> c[0] >> c[1] >> c[2];
    for (int a = 0; a < 9; ++a) in >> I(a / 3, a % 3);
    JointIndex id = add_joint(model, parent, kind, axis, SE3(R, p), "j" + std::to_string(j));
    model.appendBodyToJoint(id, Inertia(m, c, I), SE3::Identity());
  }
  Data data(model);
  const int S = 256;
  std::vector<Eigen::VectorXd> qs, vs, ts;
  for (int s = 0; s < S; ++s) {
    qs.push_back(randomConfiguration(model, -Eigen::VectorXd::Ones(model.nq), Eigen::VectorXd::Ones(model.nq)));
    vs.push_back(Eigen::VectorXd::Random(model.nv));
    ts.push_back(Eigen::VectorXd::Random(model.nv));
  }
  const std::string kernel = argv[2];
  const long calls = std::atol(argv[3]);
  int k = 0;
  for (long i = 0; i < calls; ++i) {
    k = (k + 1) & (S - 1);
    if (kernel == "rnea") rnea(model, data, qs[k], vs[k], ts[k]);
    else if (kernel == "crba") crba(model, data, qs[k], Convention::WORLD);
    else if (kernel == "aba") aba(model, data, qs[k], vs[k], ts[k], Convention::WORLD);
    else if (kernel == "jacobians") computeJointJacobians(model, data, qs[k]);
    else if (kernel == "fk") forwardKinematics(model, data, qs[k]);
    else if (kernel == "rnea_derivatives") computeRNEADerivatives(model, data, qs[k], vs[k], ts[k]);
    else if (kernel == "aba_derivatives") computeABADerivatives(model, data, qs[k], vs[k], ts[k]);
    else { std::cerr << "unknown kernel " << kernel << "\n"; return 2; }
  }
  double sink = data.tau.sum() + data.ddq.sum() + data.M.sum() + data.J.sum() + data.oMi[1].translation().sum() +
               data.dtau_dq.sum() + data.ddq_dq.sum() + data.Minv.sum();
  return sink == 12345.678 ? 1 : 0;
}
