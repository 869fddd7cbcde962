// Exports of a calibration checked by their consumers' own conventions: the URDF parsed
// back by Debian's urdfdom (the parser ROS uses) gives the same transform; the tf command
// lines carry translation and quaternion; the YAML covariance is in ROS's order; the
// inverse's covariance matches the spread of inverted samples.
#include "lkcalib/io/calibration_export.h"

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <random>
#include <sstream>

#include "lkcalib/common/format.h"

namespace lkcalib {
namespace {

RigidTransform Example() {
  RigidTransform t;
  t.rotation = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(2.1, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation = Eigen::Vector3d(0.03, -0.11, 0.072);
  return t;
}

TEST(CalibrationExport, UrdfParsedBackByUrdfdomGivesTheTransform) {
  for (const bool inverse : {false, true}) {
    ExportOptions options;
    options.format = ExportFormat::kUrdf;
    options.inverse = inverse;
    const std::string xml = FormatExport(Example(), std::nullopt, options, "rt", "cal.yaml");
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
    ASSERT_TRUE(model) << xml;
    const std::string parent = inverse ? "laser" : "camera_depth_optical_frame";
    const std::string child = inverse ? "camera_depth_optical_frame" : "laser";
    const urdf::JointConstSharedPtr joint = model->getJoint(parent + "_to_" + child);
    ASSERT_TRUE(joint);
    EXPECT_EQ(joint->type, urdf::Joint::FIXED);
    EXPECT_EQ(joint->parent_link_name, parent);
    EXPECT_EQ(joint->child_link_name, child);
    const urdf::Pose& pose = joint->parent_to_joint_origin_transform;
    double x, y, z, w;
    pose.rotation.getQuaternion(x, y, z, w);
    const Eigen::Matrix3d rotation = Eigen::Quaterniond(w, x, y, z).toRotationMatrix();
    RigidTransform expected = Example();
    if (inverse) {
      expected.rotation = Example().rotation.transpose();
      expected.translation = -expected.rotation * Example().translation;
    }
    EXPECT_LT((rotation - expected.rotation).norm(), 1e-9) << xml;
    EXPECT_NEAR(pose.position.x, expected.translation.x(), 1e-12);
    EXPECT_NEAR(pose.position.z, expected.translation.z(), 1e-12);
  }
}

TEST(CalibrationExport, RollPitchYawIsUrdfsConventionIncludingGimbalLock) {
  for (const double pitch : {0.4, M_PI / 2, -M_PI / 2}) {
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    const Eigen::Vector3d rpy = RollPitchYaw(r);
    const Eigen::Matrix3d back = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
    EXPECT_LT((back - r).norm(), 1e-9) << pitch;
  }
}

TEST(CalibrationExport, TfCommandLinesAndYaml) {
  ExportOptions options;
  options.format = ExportFormat::kRos1Tf;
  options.parent_frame = "base_camera";
  const std::string ros1 = FormatExport(Example(), std::nullopt, options, "rt", "cal.yaml");
  const std::string xyz = RoundTrip(0.03) + " " + RoundTrip(-0.11) + " " + RoundTrip(0.072);
  EXPECT_NE(ros1.find("rosrun tf2_ros static_transform_publisher " + xyz + " "), std::string::npos)
      << ros1;
  EXPECT_NE(ros1.find(" base_camera laser\n"), std::string::npos) << ros1;
  options.format = ExportFormat::kRos2Tf;
  const std::string ros2 = FormatExport(Example(), std::nullopt, options, "rt", "cal.yaml");
  EXPECT_NE(ros2.find("ros2 run tf2_ros static_transform_publisher --x " + RoundTrip(0.03) +
                      " --y " + RoundTrip(-0.11) + " --z " + RoundTrip(0.072) + " --qx "),
            std::string::npos)
      << ros2;
  EXPECT_NE(ros2.find("--frame-id base_camera --child-frame-id laser"), std::string::npos);
  // The quaternion printed is the rotation's (w >= 0).
  const Eigen::Quaterniond q(Example().rotation);
  std::ostringstream qw;
  qw << "--qw " << std::abs(q.w());
  EXPECT_NE(ros2.find(qw.str().substr(0, 10)), std::string::npos) << ros2;

  options.format = ExportFormat::kYaml;
  Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Zero();
  cov(0, 0) = 1e-4;  // rotation x
  cov(3, 3) = 4e-6;  // translation x
  cov(0, 3) = cov(3, 0) = 1e-5;
  const std::string yaml = FormatExport(Example(), cov, options, "rt", "cal.yaml");
  // ROS order: x first, then the rotations: (0,0) is the translation's, (3,3) the rotation's.
  EXPECT_NE(yaml.find("covariance: [3.9999999999999998e-06, 0, 0, 1.0000000000000001e-05"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("parent_frame: base_camera\nchild_frame: laser"), std::string::npos);
}

TEST(CalibrationExport, TheInverseCovarianceMatchesInvertedSamples) {
  const RigidTransform mean = Example();
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Random() * 0.01;
  const Eigen::Matrix<double, 6, 6> cov = a * a.transpose();
  const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(cov);
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  const Eigen::Matrix3d inverse_rotation = mean.rotation.transpose();
  const Eigen::Vector3d inverse_translation = -inverse_rotation * mean.translation;
  Eigen::Matrix<double, 6, 6> empirical = Eigen::Matrix<double, 6, 6>::Zero();
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix<double, 6, 1> z;
    for (int k = 0; k < 6; ++k) z(k) = normal(rng);
    const Eigen::Matrix<double, 6, 1> d = llt.matrixL() * z;
    const Eigen::Vector3d w = d.head<3>();
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * mean.rotation;
    const Eigen::Vector3d t = mean.translation + d.tail<3>();
    const Eigen::Matrix3d ri = r.transpose();
    const Eigen::Vector3d ti = -ri * t;
    const Eigen::AngleAxisd dw(ri * inverse_rotation.transpose());
    Eigen::Matrix<double, 6, 1> e;
    e << dw.angle() * dw.axis(), ti - inverse_translation;
    empirical += e * e.transpose() / n;
  }
  const Eigen::Matrix<double, 6, 6> predicted = InverseCovariance(mean, cov);
  EXPECT_LT((empirical - predicted).norm(), 0.05 * predicted.norm());
}

}  // namespace
}  // namespace lkcalib
