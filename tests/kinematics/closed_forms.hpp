#pragma once
// Test oracles for the analytic inverse geometry: the book's DH tables (spec/10 §4.1, Tables
// 1.1 and 1.2) as hand-built Robots, and the book's printed closed forms (§4.2–§4.14,
// (1.122)–(1.169), (1.185)–(1.213), (2.63)–(2.73), with fix #14), typed in independently of the
// library's DH code so that the generic chain can be checked against them.
#include <cmath>
#include <string>
#include <vector>

#include "trajkit/core/angle.hpp"
#include "trajkit/core/frame.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::closed_forms {

// ---------------------------------------------------------------------------------------------
// DH tables (θ, d, a, α per row; the variable's entry is its offset, 0 here: no joint offsets)

inline DHJoint dh(double theta, double d, double a, double alpha, JointVariable v = JointVariable::Theta) {
  DHJoint j;
  j.theta = theta;
  j.d = d;
  j.a = a;
  j.alpha = alpha;
  j.variable = v;
  return j;
}

inline Robot makeRobot(const std::string& name, std::vector<DHJoint> rows, const std::string& family = "") {
  Robot r;
  r.name = name;
  r.joints = std::move(rows);
  r.links.resize(r.joints.size());
  r.actuators.resize(r.joints.size());
  r.ik_family = family;
  return r;
}

inline Robot append(const Robot& arm, const Robot& wrist, const std::string& name, const std::string& family = "") {
  Robot r = concatenate(arm, wrist, name);
  r.ik_family = family;
  return r;
}

constexpr double h90 = kPi / 2;
using JV = JointVariable;

// Table 1.1 — arms
inline Robot stanfordArm(double d2) {
  return makeRobot("stanford_arm", {dh(0, 0, 0, -h90), dh(0, d2, 0, h90), dh(0, 0, 0, 0, JV::D)});
}
inline Robot elbowArm(double a2, double a3) {
  return makeRobot("elbow_arm", {dh(0, 0, 0, h90), dh(0, 0, a2, 0), dh(0, 0, a3, 0)});
}
inline Robot ibmArm() {
  return makeRobot("ibm_rs7565_arm", {dh(0, 0, 0, -h90, JV::A), dh(0, 0, 0, h90, JV::D), dh(0, 0, 0, 0, JV::D)});
}
inline Robot fanucArm(double a2) {
  return makeRobot("fanuc_m1_arm", {dh(0, 0, 0, 0, JV::D), dh(0, 0, a2, -h90), dh(0, 0, 0, 0, JV::D)});
}
inline Robot unimateArm() {
  return makeRobot("unimate_4000b_arm", {dh(0, 0, 0, -h90), dh(0, 0, 0, h90), dh(0, 0, 0, 0, JV::D)});
}
inline Robot pumaArm(double d2, double a2) {
  return makeRobot("puma_book_arm", {dh(0, 0, 0, -h90), dh(0, d2, a2, 0), dh(0, 0, 0, h90)});
}
inline Robot scaraArm(double a2, double a3) {
  return makeRobot("scara_arm", {dh(0, 0, 0, 0, JV::D), dh(0, 0, a2, 0), dh(0, 0, a3, 0)});
}

// Table 1.2 — wrists (rows 4..6)
inline Robot eulerWrist() { return makeRobot("euler_wrist", {dh(0, 0, 0, -h90), dh(0, 0, 0, h90), dh(0, 0, 0, 0)}); }
inline Robot rpyWrist() {
  return makeRobot("rpy_wrist", {dh(0, 0, 0, -h90), dh(0, 0, 0, h90), dh(0, 0, 0, 0, JV::Alpha)});
}
inline Robot elbowWrist(double a4) {
  return makeRobot("elbow_wrist", {dh(0, 0, a4, -h90), dh(0, 0, 0, h90), dh(0, 0, 0, 0)});
}
inline Robot pumaWrist(double d4, double d6 = 0) {
  return makeRobot("puma_book_wrist", {dh(0, d4, 0, -h90), dh(0, 0, 0, h90), dh(0, d6, 0, 0)});
}

// Complete robots with their analytic family
inline Robot pumaBook(double d2, double a2, double d4, double d6 = 0) {
  return append(pumaArm(d2, a2), pumaWrist(d4, d6), "puma_book", "puma_book");
}
inline Robot elbow(double a2, double a3, double a4) {
  return append(elbowArm(a2, a3), elbowWrist(a4), "elbow", "elbow");
}
inline Robot stanford(double d2) { return append(stanfordArm(d2), eulerWrist(), "stanford", "stanford"); }
/// SCARA arm + tool roll about z (row θ4, d4, 0, 0)
inline Robot scara(double a2, double a3, double d4 = 0) {
  Robot r = scaraArm(a2, a3);
  r.joints.push_back(dh(0, d4, 0, 0));
  r.links.resize(4);
  r.actuators.resize(4);
  r.name = "scara";
  r.ik_family = "scara";
  return r;
}
/// The real PUMA 560 (d, a, α per link: 0,0,90°; 0,0.4318,0; 0.15005,0.0203,−90°; 0.4318,0,90°;
/// 0,0,−90°; 0,0,0).
inline Robot puma560(double a2 = 0.4318, double d3 = 0.15005, double a3 = 0.0203, double d4 = 0.4318,
                     double d6 = 0) {
  return makeRobot("puma560",
                   {dh(0, 0, 0, h90), dh(0, 0, a2, 0), dh(0, d3, a3, -h90), dh(0, d4, 0, h90), dh(0, 0, 0, -h90),
                    dh(0, d6, 0, 0)},
                   "puma560");
}

// ---------------------------------------------------------------------------------------------
// Closed forms, written as printed (rows of the 4×4 matrix; last row 0 0 0 1 implied)

inline Frame M(double r00, double r01, double r02, double p0, double r10, double r11, double r12, double p1,
               double r20, double r21, double r22, double p2) {
  Mat3 R;
  R << r00, r01, r02, r10, r11, r12, r20, r21, r22;
  return Frame(R, Vec3(p0, p1, p2));
}

struct CS {
  double c, s;
  explicit CS(double a) : c(std::cos(a)), s(std::sin(a)) {}
};

// Ex. 1.8 Stanford arm
inline Frame stanfordT01(double t1) { CS a(t1); return M(a.c, 0, -a.s, 0, a.s, 0, a.c, 0, 0, -1, 0, 0); }  // (1.122)
inline Frame stanfordT12(double t2, double d2) { CS a(t2); return M(a.c, 0, a.s, 0, a.s, 0, -a.c, 0, 0, 1, 0, d2); }  // (1.123)
inline Frame transZ(double d) { return Frame::Trans(Vec3(0, 0, d)); }  // (1.124), (1.132), (1.134), (1.136)
inline Frame stanfordT03(double t1, double t2, double d3, double d2) {  // (1.125)
  CS a(t1), b(t2);
  return M(a.c * b.c, -a.s, a.c * b.s, a.c * b.s * d3 - a.s * d2,
           a.s * b.c, a.c, a.s * b.s, a.s * b.s * d3 + a.c * d2,
           -b.s, 0, b.c, b.c * d3);
}
// Ex. 1.9 Elbow arm
inline Frame elbowT01(double t1) { CS a(t1); return M(a.c, 0, a.s, 0, a.s, 0, -a.c, 0, 0, 1, 0, 0); }  // (1.126)
inline Frame planarLink(double t, double len) {  // (1.127), (1.128)
  CS a(t);
  return M(a.c, -a.s, 0, a.c * len, a.s, a.c, 0, a.s * len, 0, 0, 1, 0);
}
inline Frame elbowT03(double t1, double t2, double t3, double a2, double a3) {  // (1.129)
  CS a(t1), b(t2), bc(t2 + t3);
  const double r = bc.c * a3 + b.c * a2;
  return M(a.c * bc.c, -a.c * bc.s, a.s, a.c * r,
           a.s * bc.c, -a.s * bc.s, -a.c, a.s * r,
           bc.s, bc.c, 0, bc.s * a3 + b.s * a2);
}
// Ex. 1.10 IBM RS-7565
inline Frame ibmT01(double a1) { return M(1, 0, 0, a1, 0, 0, 1, 0, 0, -1, 0, 0); }  // (1.130)
inline Frame ibmT12(double d2) { return M(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, d2); }  // (1.131)
inline Frame ibmT03(double a1, double d2, double d3) { return M(1, 0, 0, a1, 0, 1, 0, d2, 0, 0, 1, d3); }  // (1.133)
// Ex. 1.11 Fanuc M1
inline Frame fanucT12(double t2, double a2) {  // (1.135)
  CS b(t2);
  return M(b.c, 0, -b.s, b.c * a2, b.s, 0, b.c, b.s * a2, 0, -1, 0, 0);
}
inline Frame fanucT03(double d1, double t2, double d3, double a2) {  // (1.137)
  CS b(t2);
  return M(b.c, 0, -b.s, b.c * a2 - b.s * d3, b.s, 0, b.c, b.s * a2 + b.c * d3, 0, -1, 0, d1);
}
// Ex. 1.12 Unimate 4000B
inline Frame unimateT03(double t1, double t2, double d3) {  // (1.141)
  CS a(t1), b(t2);
  return M(a.c * b.c, -a.s, a.c * b.s, a.c * b.s * d3, a.s * b.c, a.c, a.s * b.s, a.s * b.s * d3, -b.s, 0, b.c,
           b.c * d3);
}
// Ex. 1.13 Puma-560 arm
inline Frame pumaT01(double t1) { return stanfordT01(t1); }  // (1.142)
inline Frame pumaT12(double t2, double d2, double a2) {  // (1.143)
  CS b(t2);
  return M(b.c, -b.s, 0, b.c * a2, b.s, b.c, 0, b.s * a2, 0, 0, 1, d2);
}
inline Frame pumaT23(double t3) { CS c(t3); return M(c.c, 0, c.s, 0, c.s, 0, -c.c, 0, 0, 1, 0, 0); }  // (1.144)
inline Frame pumaT03(double t1, double t2, double t3, double d2, double a2) {  // (1.145)
  CS a(t1), b(t2), bc(t2 + t3);
  return M(a.c * bc.c, -a.s, a.c * bc.s, a.c * b.c * a2 - a.s * d2,
           a.s * bc.c, a.c, a.s * bc.s, a.s * b.c * a2 + a.c * d2,
           -bc.s, 0, bc.c, -b.s * a2);
}
// Ex. 1.14 SCARA arm
inline Frame scaraT03(double d1, double t2, double t3, double a2, double a3) {  // (1.149)
  CS b(t2), bc(t2 + t3);
  return M(bc.c, -bc.s, 0, bc.c * a3 + b.c * a2, bc.s, bc.c, 0, bc.s * a3 + b.s * a2, 0, 0, 1, d1);
}
// Ex. 1.15 Euler wrist
inline Frame eulerT34(double t4) { CS d(t4); return M(d.c, 0, -d.s, 0, d.s, 0, d.c, 0, 0, -1, 0, 0); }  // (1.150)
inline Frame eulerT45(double t5) { CS e(t5); return M(e.c, 0, e.s, 0, e.s, 0, -e.c, 0, 0, 1, 0, 0); }  // (1.151)
inline Frame rotZ4(double t6) { CS f(t6); return M(f.c, -f.s, 0, 0, f.s, f.c, 0, 0, 0, 0, 1, 0); }  // (1.152), (1.160)
inline Mat3 eulerMatrix(double t4, double t5, double t6) {  // (1.153) with fix #14: (3,1) = −S5C6
  CS d(t4), e(t5), f(t6);
  Mat3 R;
  R << d.c * e.c * f.c - d.s * f.s, -d.c * e.c * f.s - d.s * f.c, d.c * e.s,
       d.s * e.c * f.c + d.c * f.s, -d.s * e.c * f.s + d.c * f.c, d.s * e.s,
       -e.s * f.c, e.s * f.s, e.c;
  return R;
}
inline Frame eulerT36(double t4, double t5, double t6) { return Frame::Rot(eulerMatrix(t4, t5, t6)); }  // (1.153)
// Ex. 1.16 RPY wrist (C6 = cos α6, S6 = sin α6)
inline Frame rotX4(double a6) { CS f(a6); return M(1, 0, 0, 0, 0, f.c, -f.s, 0, 0, f.s, f.c, 0); }  // (1.156)
inline Frame rpyT36(double t4, double t5, double a6) {  // (1.157)
  CS d(t4), e(t5), f(a6);
  return M(d.c * e.c, -d.s * f.c + d.c * e.s * f.s, d.s * f.s + d.c * e.s * f.c, 0,
           d.s * e.c, d.c * f.c + d.s * e.s * f.s, -d.c * f.s + d.s * e.s * f.c, 0,
           -e.s, e.c * f.s, e.c * f.c, 0);
}
// Ex. 1.17 Elbow wrist
inline Frame elbowT34(double t4, double a4) {  // (1.158)
  CS d(t4);
  return M(d.c, 0, -d.s, d.c * a4, d.s, 0, d.c, d.s * a4, 0, -1, 0, 0);
}
inline Frame elbowT36(double t4, double t5, double t6, double a4) {  // (1.161)
  CS d(t4);
  return Frame(eulerMatrix(t4, t5, t6), Vec3(d.c * a4, d.s * a4, 0));
}
// Ex. 1.18 Puma wrist, with the optional d6 (spec §4.12)
inline Frame pumaT34(double t4, double d4) {  // (1.162)
  CS d(t4);
  return M(d.c, 0, -d.s, 0, d.s, 0, d.c, 0, 0, -1, 0, d4);
}
inline Frame pumaT36(double t4, double t5, double t6, double d4, double d6 = 0) {  // (1.163)
  const Mat3 E = eulerMatrix(t4, t5, t6);
  return Frame(E, Vec3(0, 0, d4) + d6 * E.col(2));
}
// Ex. 1.19 complete Puma-560   (1.167), with d6 n added (spec §4.13)
inline Frame pumaT06(const VecX& q, double d2, double a2, double d4, double d6 = 0) {
  const double C1 = std::cos(q[0]), S1 = std::sin(q[0]), C2 = std::cos(q[1]), S2 = std::sin(q[1]);
  const double C23 = std::cos(q[1] + q[2]), S23 = std::sin(q[1] + q[2]);
  const double C4 = std::cos(q[3]), S4 = std::sin(q[3]), C5 = std::cos(q[4]), S5 = std::sin(q[4]);
  const double C6 = std::cos(q[5]), S6 = std::sin(q[5]);
  const double lx = C1 * C23 * (C4 * C5 * C6 - S4 * S6) - S1 * (S4 * C5 * C6 + C4 * S6) - C1 * S23 * S5 * C6;
  const double ly = S1 * C23 * (C4 * C5 * C6 - S4 * S6) + C1 * (S4 * C5 * C6 + C4 * S6) - S1 * S23 * S5 * C6;
  const double lz = -S23 * (C4 * C5 * C6 - S4 * S6) - C23 * S5 * C6;
  const double mx = -C1 * C23 * (C4 * C5 * S6 + S4 * C6) - S1 * (-S4 * C5 * S6 + C4 * C6) + C1 * S23 * S5 * S6;
  const double my = -S1 * C23 * (C4 * C5 * S6 + S4 * C6) + C1 * (-S4 * C5 * S6 + C4 * C6) + S1 * S23 * S5 * S6;
  const double mz = S23 * (C4 * C5 * S6 + S4 * C6) + C23 * S5 * S6;
  const double nx = C1 * C23 * C4 * S5 - S1 * S4 * S5 + C1 * S23 * C5;
  const double ny = S1 * C23 * C4 * S5 + C1 * S4 * S5 + S1 * S23 * C5;
  const double nz = -S23 * C4 * S5 + C23 * C5;
  const double px = C1 * C2 * a2 - S1 * d2 + C1 * S23 * d4;
  const double py = S1 * C2 * a2 + C1 * d2 + S1 * S23 * d4;
  const double pz = -S2 * a2 + C23 * d4;
  return M(lx, mx, nx, px + d6 * nx, ly, my, ny, py + d6 * ny, lz, mz, nz, pz + d6 * nz);
}
/// T_{0,E} = [[l m n p + d_E n]]   (1.168)–(1.169)
inline Frame pumaT0E(const VecX& q, double d2, double a2, double d4, double dE) {
  Frame T = pumaT06(q, d2, a2, d4);
  T.p += dE * T.R.col(2);
  return T;
}
// Ex. 2.1 Stanford arm + Euler wrist
inline Frame stanfordT46(double t5, double t6) {  // (2.63)
  CS e(t5), f(t6);
  return M(e.c * f.c, -e.c * f.s, e.s, 0, e.s * f.c, -e.s * f.s, -e.c, 0, f.s, f.c, 0, 0);
}
inline Frame stanfordT16(const VecX& q, double d2) {  // (2.66)–(2.69)
  const double C2 = std::cos(q[1]), S2 = std::sin(q[1]), d3 = q[2];
  const double C4 = std::cos(q[3]), S4 = std::sin(q[3]), C5 = std::cos(q[4]), S5 = std::sin(q[4]);
  const double C6 = std::cos(q[5]), S6 = std::sin(q[5]);
  const double a = C4 * C5 * C6 - S4 * S6, b = C4 * C5 * S6 + S4 * C6;
  return M(C2 * a - S2 * S5 * C6, -C2 * b + S2 * S5 * S6, C2 * C4 * S5 + S2 * C5, S2 * d3,
           S2 * a + C2 * S5 * C6, -S2 * b - C2 * S5 * S6, S2 * C4 * S5 - C2 * C5, -C2 * d3,
           S4 * C5 * C6 + C4 * S6, -S4 * C5 * S6 + C4 * C6, S4 * S5, d2);
}
inline Frame stanfordT06(const VecX& q, double d2) {  // (2.70)–(2.73)
  const double C1 = std::cos(q[0]), S1 = std::sin(q[0]), C2 = std::cos(q[1]), S2 = std::sin(q[1]), d3 = q[2];
  const double C4 = std::cos(q[3]), S4 = std::sin(q[3]), C5 = std::cos(q[4]), S5 = std::sin(q[4]);
  const double C6 = std::cos(q[5]), S6 = std::sin(q[5]);
  const double a = C4 * C5 * C6 - S4 * S6, b = C4 * C5 * S6 + S4 * C6;
  const double lx = C1 * (C2 * a - S2 * S5 * C6) - S1 * (S4 * C5 * C6 + C4 * S6);
  const double ly = S1 * (C2 * a - S2 * S5 * C6) + C1 * (S4 * C5 * C6 + C4 * S6);
  const double lz = -S2 * a - C2 * S5 * C6;
  const double mx = C1 * (-C2 * b + S2 * S5 * S6) - S1 * (-S4 * C5 * S6 + C4 * C6);
  const double my = S1 * (-C2 * b + S2 * S5 * S6) + C1 * (-S4 * C5 * S6 + C4 * C6);
  const double mz = S2 * b + C2 * S5 * S6;
  const double nx = C1 * (C2 * C4 * S5 + S2 * C5) - S1 * S4 * S5;
  const double ny = S1 * (C2 * C4 * S5 + S2 * C5) + C1 * S4 * S5;
  const double nz = -S2 * C4 * S5 + C2 * C5;
  return M(lx, mx, nx, C1 * S2 * d3 - S1 * d2, ly, my, ny, S1 * S2 * d3 + C1 * d2, lz, mz, nz, C2 * d3);
}
// Ex. 1.21 Elbow manipulator pieces
inline Frame elbowT13(double t2, double t3, double a2, double a3) {  // (1.185)
  CS b(t2), bc(t2 + t3);
  return M(bc.c, -bc.s, 0, bc.c * a3 + b.c * a2, bc.s, bc.c, 0, bc.s * a3 + b.s * a2, 0, 0, 1, 0);
}
inline Frame elbowT04(const VecX& q, double a2, double a3, double a4) {  // (1.192)
  CS a(q[0]), b(q[1]), bc(q[1] + q[2]), bcd(q[1] + q[2] + q[3]);
  return M(a.c * bcd.c, -a.s, -a.c * bcd.s, a.c * bcd.c * a4 + a.c * (bc.c * a3 + b.c * a2),
           a.s * bcd.c, a.c, -a.s * bcd.s, a.s * bcd.c * a4 + a.s * (bc.c * a3 + b.c * a2),
           bcd.s, 0, bcd.c, bcd.s * a4 + bc.s * a3 + b.s * a2);
}
inline Frame elbowT04inv(const VecX& q, double a2, double a3, double a4) {  // (1.193)
  CS a(q[0]), d(q[3]), cd(q[2] + q[3]), bcd(q[1] + q[2] + q[3]);
  return M(a.c * bcd.c, a.s * bcd.c, bcd.s, -a4 - d.c * a3 - cd.c * a2,
           -a.s, a.c, 0, 0,
           -a.c * bcd.s, -a.s * bcd.s, bcd.c, d.s * a3 + cd.s * a2);
}
inline Mat3 elbowA05inv(const VecX& q) {  // (1.213)
  CS a(q[0]), bcd(q[1] + q[2] + q[3]), e(q[4]);
  Mat3 R;
  R << a.c * bcd.c * e.c - a.s * e.s, a.s * bcd.c * e.c + a.c * e.s, bcd.s * e.c,
       -a.c * bcd.s, -a.s * bcd.s, bcd.c,
       a.c * bcd.c * e.s + a.s * e.c, a.s * bcd.c * e.s - a.c * e.c, bcd.s * e.s;
  return R;
}

}  // namespace trajkit::closed_forms
