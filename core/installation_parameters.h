// The installation's parameters, one value type per section of the file
// (docs/installation-schema.md lists every key with its unit): what the
// models of each layer take. Plain values in SI (m, kg, s, N, Pa; angles in
// radians whatever the file's `_deg` keys say), with no file or TOML key of
// their own: core/installation.h reads them, core/parameter_checks.h checks
// each type once (for the reader and any other front end).
//
// Frames (docs/conventions.md): A = rope centre at the grip; x outside (away
// from the bull-wheel axis), y along the rope in the direction of travel, z up.
// Body 1 (grip) has origin A and axes x1 y1 z1; body 2 (hanger arm + chair +
// payload) has origin C (the hanger pin) and axes x2 y2 z2. Positions are given
// with all angles zero (chair hanging at rest on the straight rope), so body-1
// and body-2 axes coincide with K0 there.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace simchair {

struct RopeParameters {
  double diameter_m = 0.0;
  double tension_N = 0.0;
  double speed_m_per_s = 0.0;               // nominal
  std::vector<double> speeds_m_per_s;       // sweep
};

struct BullWheelParameters {
  double rope_radius_m = 0.0;               // radius of the rope centre line
  double wrap_angle_rad = 0.0;
  double straight_before_m = 0.0;           // phase 1 length
  double straight_after_m = 0.0;            // phase 3 length
  double entry_lift_m = 0.0;                // intended outward movement of A (paper Fig. 4)
  double entry_ramp_length_m = 0.0;         // travel over which it builds up / decays
  // Entry and exit of the accompanying frame K0 (docs/dynamics.md "Entry and
  // exit"): K0 takes the heading of the chord of the rope path over this
  // length centred on A; 0 = the sudden switch of Omega.
  double entry_transition_length_m = 0.0;
  // At a sudden switch (transition length 0): kMomentum keeps the generalized
  // momenta dT/dq' continuous (the limit of a finite transition); kPaper keeps
  // the rates q' continuous (the paper's SIMCHAIR; an impulse no spring can give).
  enum class Switch { kMomentum, kPaper };
  Switch entry_switch = Switch::kMomentum;
};

struct LinerParameters {
  std::filesystem::path pulltest;           // absolute (resolved against the file)
  std::filesystem::path pulltest_geometry;  // absolute
  double torsion_stiffness_Nm_per_rad = 0.0;       // about z1, on the wheel
  double torsion_damping_Nms_per_rad = 0.0;
  double rope_torsion_stiffness_Nm_per_rad = 0.0;  // about z1, on the straight rope
  double rope_torsion_damping_Nms_per_rad = 0.0;
  double swing_damping_Nms_per_rad = 0.0;          // about y0, in the liner
};

// The cross-section A-A as a stress-carrying section ([grip.section_aa] in
// its table form, docs/installation-schema.md): a designation or explicit
// properties in the section's axes x1, y1 (normal z1), and notch factors.
// Turned into section properties by characteristics/section_stresses.h.
struct GripSectionParameters {
  bool described = false;                   // false: the array form (position only, no stresses)
  std::string designation;                  // "ROUND D", "CHS DxT", "RECT BxH" (mm); empty: explicit
  double area_m2 = 0.0;                     // explicit form (0 where not given)
  double I_x_m4 = 0.0, I_y_m4 = 0.0;        // optional, for the record
  double W_x_m3 = 0.0, W_y_m3 = 0.0;        // elastic section moduli about x1, y1
  double W_t_m3 = 0.0;                      // torsion: tau_max = T / W_t
  double shear_area_x_m2 = 0.0, shear_area_y_m2 = 0.0;  // tau_max = Q / A_s
  double K_t_normal = 1.0, K_t_shear = 1.0; // stress concentration factors
  std::string where;                        // "FILE: grip.section_aa", for later errors
};

// The fatigue assessment of section A-A ([fatigue], docs/installation-schema.md).
struct FatigueSpectrumEntry {
  int load_case_id = 0;
  double speed_m_per_s = 0.0;
  double share = 0.0;                       // of all passages
};

struct FatigueParameters {
  bool present = false;
  double delta_sigma_C_Pa = 0.0;            // EN 1993-1-9 detail category (0 with explicit points)
  double m1 = 3.0, m2 = 5.0, knee_cycles = 5e6, cutoff_cycles = 1e8;
  std::vector<std::pair<double, double>> sn_points;  // [cycles, range_Pa]; non-empty replaces the above
  double partial_factor = 1.0;              // gamma_Mf
  double load_factor = 1.0;                 // gamma_Ff
  double passages_per_hour = 0.0;
  double hours_per_year = 0.0;
  double design_life_years = 40.0;          // for the equivalent range Delta_sigma_E,2
  std::vector<FatigueSpectrumEntry> spectrum;
  std::string where;                        // "FILE: fatigue"
};

struct GripParameters {  // body 1
  double mass_kg = 0.0;
  Eigen::Vector3d p_AG1_1 = Eigen::Vector3d::Zero();   // centre of mass from A
  Eigen::Matrix3d I_G1_1 = Eigen::Matrix3d::Zero();    // about G1, body-1 axes
  Eigen::Vector3d p_AC_1 = Eigen::Vector3d::Zero();    // hanger pin C from A; pin axis x1
  Eigen::Vector3d p_AS_1 = Eigen::Vector3d::Zero();    // centre of cross-section A-A
  GripSectionParameters section_aa;                    // its shape, when described
};

struct HangerChairParameters {  // body 2 without payload
  double mass_kg = 0.0;
  Eigen::Vector3d p_CG2_2 = Eigen::Vector3d::Zero();   // centre of mass from C
  Eigen::Matrix3d I_G2_2 = Eigen::Matrix3d::Zero();    // about its centre of mass
};

struct SeatParameters {
  std::vector<double> lateral_m;            // x of each seat from A; index 0 outermost
  double height_m = 0.0;                    // z of a seated passenger's centre of mass from A
  double forward_m = 0.0;                   // y of it from A
  Eigen::Matrix3d passenger_inertia_kgm2 = Eigen::Matrix3d::Zero();  // of an 80 kg passenger
  static constexpr double kReferencePassengerMass_kg = 80.0;
};

struct RubberMaterial {
  enum class Model { kNeoHookean, kMooneyRivlin };
  std::string name;
  Model model = Model::kNeoHookean;
  double c10_Pa = 0.0;
  double c01_Pa = 0.0;                      // zero for neo-Hookean
  double bulk_modulus_Pa = 0.0;
  // Dimensionless loss factor eta of the rubber's hysteresis (key loss_factor,
  // default 0): not used by the elastic FE of `simchair rubber`; simulate makes
  // the ring contact dissipative with it (dynamics/ring_contact_damping.h).
  double loss_factor = 0.0;
  static constexpr double kMaximumLossFactor = 1.0;
  double ShearModulus_Pa() const { return 2.0 * (c10_Pa + c01_Pa); }
};

// Nearly incompressible rubber: bulk modulus at least this many times the
// shear modulus (the 2-D model's mean-dilatation elements are made for it).
// The one bound, checked by the installation reader and by the material.
inline constexpr double kMinimumBulkToShearModulus = 10.0;

// Mesh and load-stepping controls of a rubber contact model (extension keys;
// each has a default, see the schema).
struct RubberModelControls {
  double element_size_m = 0.0;              // target edge length away from contact
  double contact_element_size_m = 0.0;      // target edge length at the contact zone
  double max_depth_fraction = 0.0;          // indentation depth / rubber thickness at the end
  int depth_increments = 0;                 // requested increments (cut back automatically)
  static constexpr int kMinimumDepthIncrements = 2, kMaximumDepthIncrements = 10000;
  // Key dimension: which indentation model (fe/indentation_model.h) -- 2, the
  // planar section; 3, the hold-down insert's 3-D segment (issue 30; the
  // cushion stays 2-D).
  int dimension = kPlanarDimension;
  static constexpr int kPlanarDimension = 2, kSolidDimension = 3;
  // Key segment_deg: the 3-D insert's segment of the ring (deg), modelled as
  // its half by the symmetry plane through the head's centre (the paper's 5 deg).
  double segment_deg = kDefaultSegmentDeg;
  static constexpr double kDefaultSegmentDeg = 5.0, kMaximumSegmentDeg = 30.0;
  // Key sweep: how the 3-D insert's section is swept, "arc" (along the ring's
  // arc about the wheel's axis, the whole section: that axis is oblique to the
  // section's symmetry line) or "straight" (a prism of the half section: the
  // ring's curvature neglected, half the cost; the CalculiX peer's model).
  std::string sweep = kArcSweep;
  static constexpr const char* kArcSweep = "arc";
  static constexpr const char* kStraightSweep = "straight";
  std::vector<Eigen::Vector2d> profile_m;   // optional user cross-section polygon; empty = generated
};

struct HoldDownRingParameters {
  double lever_m = 0.0;                     // A to the head's contact point
  // The insert's contact surface, fixed to the wheel (core/ring_placement.h):
  // where the head meets it, in the wheel's radial-vertical half-plane (r from
  // the wheel axis, z from the rope's plane, up), and its normal, the direction
  // it pushes the head: insert_normal_rad below the horizontal, towards the axis.
  double insert_radius_m = 0.0;
  double insert_height_m = 0.0;
  double insert_normal_rad = 0.0;
  // Wheel angle after entry over which the insert rises from clear (retracted
  // along its normal by insert_thickness) to its full position; 0 = there from
  // the entry instant (the paper's model).
  double lead_in_angle_rad = 0.0;
  // Derived, not read: phi at first contact in the nominal state (A on the arc
  // at its nominal lift, beta = chi = 0; negative: outside swing).
  double contact_angle_rad = 0.0;
  double head_radius_m = 0.0;
  double insert_thickness_m = 0.0;
  double insert_width_m = 0.0;
  double contact_length_m = 0.0;            // effective length of the 2-D section model
  double friction = 0.0;                    // Coulomb coefficient, rubber on steel
  // Key head_length, m: the head's straight length along the ring (the 3-D
  // insert model's; 0: a sphere of head_radius, > 0: a cylinder with
  // hemispherical ends). At most the segment's arc at insert_radius.
  double head_length_m = 0.0;
  // Key steel_stiffness, N/m: the ring's steel behind the insert under the
  // head, along the insert's normal -- what the force rises with once the
  // head has pressed the insert to its deepest computed depth (issue 26,
  // characteristics/steel_takeover.h). Default: the reference's closed form
  // (data/reference/SOURCE.md).
  double steel_stiffness_N_per_m = kReferenceSteelStiffness_N_per_m;
  static constexpr double kReferenceSteelStiffness_N_per_m = 4.0e7;
  static constexpr double kMinimumSteelStiffness_N_per_m = 1.0e6;
  static constexpr double kMaximumSteelStiffness_N_per_m = 1.0e11;
  RubberMaterial rubber;
  RubberModelControls model;
};

struct GuideRingSteelParameters {
  enum class FootSupport { kClamped, kPinned };
  double radius_m = 0.0;                    // ring centre line, from the wheel axis
  double height_m = 0.0;                    // ring centre line, z from the rope's plane (up)
  int feet = 0;
  double foot_length_m = 0.0;
  std::string ring_section;                 // e.g. "CHS 114.3x5", "RHS 120x80x6" (mm)
  std::string foot_section;
  double youngs_modulus_Pa = 0.0;
  double shear_modulus_Pa = 0.0;
  int load_points = 0;                      // positions over a half segment, foot .. mid-segment
  int elements_per_segment = 0;             // ring elements between two feet
  int elements_per_foot = 0;
  FootSupport foot_support = FootSupport::kClamped;  // at the feet's upper ends
};

struct GuideRingParameters {
  double contact_height_m = 0.0;            // z below A of the hanger arm's contact point (body 2, chair at rest)
  // Wheel angle after entry over which the ring eases from clear (its centre
  // line retracted towards the axis by the cushion's reach, tube + cushion +
  // arm) to its full radius; 0 = there from the entry instant (as before).
  double lead_in_angle_rad = 0.0;
  double arm_radius_m = 0.0;
  double friction = 0.0;
  double position_rad = 0.0;                // load position from a foot (default: mid-segment)
  RubberMaterial rubber;
  GuideRingSteelParameters steel;
  double cushion_thickness_m = 0.0;
  // Length along the ring that the plane-strain cushion force per metre is
  // multiplied by (key cushion.contact_length; default one arm diameter,
  // 2 x arm_radius: the crossing width of arm and tube, docs/rubber-model.md).
  double cushion_contact_length_m = 0.0;
  std::vector<double> approach_offsets_m;   // arm approach heights relative to the tube centre
  RubberModelControls model;
};

struct PayloadItem {
  double mass_kg = 0.0;
  std::optional<int> seat;                  // a seated passenger: index into seats.lateral
  Eigen::Vector3d p_AP = Eigen::Vector3d::Zero();  // resolved position from A (chair at rest)
  bool IsPassenger() const { return seat.has_value(); }
};

struct LoadCase {
  int id = 0;
  std::string description;
  double total_mass_kg = 0.0;               // Table 1; checked against the parts
  double phi0_rad = 0.0;                    // Table 1 initial side swing
  std::vector<PayloadItem> payload;
};

// [sensitivity] (an extension table; simchair sensitivity): the assumed
// inputs to vary one at a time around the file's values. An input is one key
// or several varied together (a material's constants scaled alike), at a low
// and a high level: absolute values, or factors on the file's value(s).
struct SensitivityInput {
  std::string name;                  // for tables and charts (default: the key)
  std::vector<std::string> keys;     // dotted installation keys, each a number in the file
  double low = 0.0, high = 0.0;      // absolute values (the keys' unit) or factors
  bool factor = false;
  std::string where;                 // "FILE: sensitivity.inputs[2] (liner.swing_damping)", for messages
};

struct SimulationControls {                 // extension table [simulation]
  double relative_tolerance = 0.0;
  double absolute_tolerance = 0.0;
  double output_interval_s = 0.0;
  // Where the load case's phi0 (and zero rates) holds: kEntry at the instant
  // the chair reaches the wheel (the start of the entry transition), phase 1
  // computed backwards from there; kStart at the start of phase 1.
  enum class InitialState { kEntry, kStart };
  InitialState initial_state = InitialState::kEntry;
  int entry_swing_phases = 0;               // 0: off; N: envelope over N phases of the entry swing
  static constexpr int kMaxEntrySwingPhases = 360;
};

}  // namespace simchair
