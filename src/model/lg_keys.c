/* lg_keys.c - the key tables of model and scenario files: one lgKey row per
 * key, the single source of its name, type, unit, range, default and
 * one-line meaning (lg_schema.h). The loader (lg_config.c) reads files with
 * them, lg_model.c's initialisers apply their defaults and lg_schema.c
 * prints the reference. Rules that relate several keys are named by their
 * check id and applied by the loader. */
#include <stddef.h>

#include "model/lg_schema.h"

/* enum names, in the enums' order */
const char *const lg_gear_types[] = {"single_bar", "four_bar", NULL};
static const char *const lg_attach_names[] = {"strut", "knee", NULL};
static const char *const lg_actuator_laws[] = {"constant", "hydraulic", NULL};
static const char *const lg_gear_command_names[] = {"extend", "retract", "hold", "unlock", NULL};
static const char *const lg_oleo_laws[] = {"linear", "polytropic", NULL};
static const char *const lg_tyre_laws[] = {"linear", "pressure", NULL};
static const char *const lg_steering_modes[] = {"fixed", "steered", "castoring", NULL};
static const char *const lg_swivel_damper_laws[] = {"linear", "orifice", NULL}; /* issue 12: swivel */
static const char *const lg_obstacle_shapes[] = {"box", "bump", "ramp", "profile", NULL};
const char *const lg_deck_motions[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
_Static_assert(sizeof lg_deck_motions / sizeof lg_deck_motions[0] == lg_deck_axes, "deck axes");

#define ANY {R_NONE, 0, R_NONE, 0}
#define GT(x) {R_GT, (x), R_NONE, 0}
#define GE(x) {R_GE, (x), R_NONE, 0}
#define LE(x) {R_NONE, 0, R_LE, (x)}
#define OPEN(a, b) {R_GT, (a), R_LT, (b)}
#define CLOSED(a, b) {R_GE, (a), R_LE, (b)}
#define OPEN_CLOSED(a, b) {R_GT, (a), R_LE, (b)}

#define SCHEMA(keys, check) {keys, sizeof keys / sizeof keys[0], check, 0, 0}
#define LIST_SCHEMA(keys, check, type, max) {keys, sizeof keys / sizeof keys[0], check, sizeof(type), max}

/* Row makers; T is #defined to the struct the table fills. The last argument
 * is the key's one-line meaning; _RULE rows add a rule a check function
 * applies (shown with the range), DEF text says what an absent key means when
 * that is not a number of the table. Units: "-" when dimensionless. */
#define NUM(n, u, fl, d, r, f, doc_) \
    {.name = n, .kind = K_NUM, .flags = fl, .unit = u, .def = d, .range = r, .offset = offsetof(T, f), .doc = doc_}
#define NUM_RULE(n, u, fl, d, r, f, rule_, doc_)                                                            \
    {.name = n, .kind = K_NUM, .flags = fl, .unit = u, .def = d, .range = r, .offset = offsetof(T, f), .doc = doc_, \
     .rule = rule_}
#define NUM_WHEN(n, u, r, f, w, wv, doc_)                                                                \
    {.name = n, .kind = K_NUM, .flags = REQ, .unit = u, .range = r, .offset = offsetof(T, f), .when = w, \
     .when_mask = BIT(wv), .doc = doc_}
#define NUM_WHEN_RULE(n, u, r, f, w, wv, rule_, doc_)                                                    \
    {.name = n, .kind = K_NUM, .flags = REQ, .unit = u, .range = r, .offset = offsetof(T, f), .when = w, \
     .when_mask = BIT(wv), .doc = doc_, .rule = rule_}
#define NUM_WHEN_MASK(n, u, r, f, w, mask, doc_)                                                         \
    {.name = n, .kind = K_NUM, .flags = REQ, .unit = u, .range = r, .offset = offsetof(T, f), .when = w, \
     .when_mask = mask, .doc = doc_}
#define NUM_WHEN_OPT(n, u, d, r, f, w, wv, doc_)                                                               \
    {.name = n, .kind = K_NUM, .flags = OPT, .unit = u, .def = d, .range = r, .offset = offsetof(T, f), .when = w, \
     .when_mask = BIT(wv), .doc = doc_}
#define NUM_WHEN_OPT_RULE(n, u, d, r, f, w, wv, rule_, doc_)                                                  \
    {.name = n, .kind = K_NUM, .flags = OPT, .unit = u, .def = d, .range = r, .offset = offsetof(T, f), .when = w, \
     .when_mask = BIT(wv), .doc = doc_, .rule = rule_}
#define INT(n, fl, d, r, f, doc_) \
    {.name = n, .kind = K_INT, .flags = fl, .unit = "-", .def = d, .range = r, .offset = offsetof(T, f), .doc = doc_}
#define BOOL(n, d, f, doc_) \
    {.name = n, .kind = K_BOOL, .flags = OPT, .unit = "-", .def = d, .offset = offsetof(T, f), .doc = doc_}
#define STR(n, f, doc_) \
    {.name = n, .kind = K_STR, .flags = REQ, .unit = "-", .offset = offsetof(T, f), .size = sizeof(((T *)0)->f), .doc = doc_}
#define STR_RULE(n, f, rule_, doc_)                                                                     \
    {.name = n, .kind = K_STR, .flags = REQ, .unit = "-", .offset = offsetof(T, f), .size = sizeof(((T *)0)->f), \
     .doc = doc_, .rule = rule_}
#define STR_OPT(n, f, def_, doc_)                                                                       \
    {.name = n, .kind = K_STR, .flags = OPT, .unit = "-", .offset = offsetof(T, f), .size = sizeof(((T *)0)->f), \
     .doc = doc_, .def_text = def_}
#define ENUM(n, names_, f, doc_) \
    {.name = n, .kind = K_ENUM, .flags = REQ, .unit = "-", .names = names_, .offset = offsetof(T, f), .doc = doc_}
#define ENUM_RULE(n, names_, f, rule_, doc_)                                                                   \
    {.name = n, .kind = K_ENUM, .flags = REQ, .unit = "-", .names = names_, .offset = offsetof(T, f), .doc = doc_, \
     .rule = rule_}
#define VEC(n, u, fl, f, doc_) {.name = n, .kind = K_VEC3, .flags = fl, .unit = u, .offset = offsetof(T, f), .doc = doc_}
#define GROUP(n, fl, s, f, def_, doc_)                                                                      \
    {.name = n, .kind = K_GROUP, .flags = fl, .unit = "-", .sub = &s, .offset = offsetof(T, f), .doc = doc_, \
     .def_text = def_}
#define GROUP_SAME(n, fl, s, def_, doc_) \
    {.name = n, .kind = K_GROUP, .flags = fl, .unit = "-", .sub = &s, .offset = 0, .doc = doc_, .def_text = def_}
#define GROUP_SAME_WHEN(n, s, w, wv, doc_)                                                                \
    {.name = n, .kind = K_GROUP, .flags = REQ, .unit = "-", .sub = &s, .offset = 0, .when = w, .when_mask = BIT(wv), \
     .doc = doc_}
#define LIST(n, s, f, cf, doc_)                                                                                 \
    {.name = n, .kind = K_LIST, .flags = OPT, .unit = "-", .sub = &s, .offset = offsetof(T, f), \
     .count_offset = offsetof(T, cf), .doc = doc_, .def_text = "none"}
#define PAIRS(n, u, fl, p, doc_) {.name = n, .kind = K_PAIRS, .flags = fl, .unit = u, .pairs = &p, .doc = doc_}
#define PAIRS_WHEN_MASK_RULE(n, u, p, w, mask, rule_, doc_)                                                  \
    {.name = n, .kind = K_PAIRS, .flags = REQ, .unit = u, .pairs = &p, .when = w, .when_mask = mask, .doc = doc_, \
     .rule = rule_}


/* --- tables, leaves first --- */

#define T lgLinkDef
static const lgKey lg_link_keys[] = {
    NUM("length_m", "m", REQ, 0, GT(0), length_m, "link length (the strut: hinge to its lower end)"),
    NUM("section_m2", "m^2", REQ, 0, GT(0), section_m2,
        "cross-section area; mass = density_kgpm3 * section_m2 * length_m, inertia of a square box section"),
    NUM("density_kgpm3", "kg/m^3", REQ, 0, GT(0), density_kgpm3, "material density"),
};
#undef T
static const lgSchema lg_link_schema = SCHEMA(lg_link_keys, LG_CHECK_LINK);

#define T lgOleoDef
static const lgKey lg_oleo_keys[] = {
    ENUM("law", lg_oleo_laws, law,
         "force law: linear F = K s + C s' (HL-20 paper), or polytropic gas spring F0 (1 - s/sm)^(-n ck) plus "
         "orifice damping sign(s') d s'^2"),
    NUM("stroke_m", "m", REQ, 0, GT(0), stroke_m,
        "usable stroke s from fully extended (top-out, s = 0) to the bottom-out stop"),
    NUM_WHEN("stiffness_npm", "N/m", GT(0), stiffness_npm, "law", lg_oleo_linear, "spring rate K"),
    NUM_WHEN("damping_nspm", "N s/m", GE(0), damping_nspm, "law", lg_oleo_linear, "damping coefficient C"),
    NUM_WHEN("preload_n", "N", GT(0), preload_n, "law", lg_oleo_polytropic, "F0, gas force at full extension"),
    NUM_WHEN_RULE("gas_length_m", "m", GT(0), gas_length_m, "law", lg_oleo_polytropic, "> stroke_m",
                  "sm, the stroke at which the gas volume would vanish"),
    NUM_WHEN("polytropic_index", "-", CLOSED(1.0, 1.67), polytropic_index, "law", lg_oleo_polytropic,
             "polytropic exponent n: 1.0 isothermal ... 1.4 adiabatic (air)"),
    NUM_WHEN("ck", "-", CLOSED(0.5, 1.5), ck, "law", lg_oleo_polytropic,
             "real-gas correction; the gas exponent is n * ck"),
    NUM_WHEN("damping_compression_nspm2", "N s^2/m^2", GE(0), damping_compression_nspm2, "law", lg_oleo_polytropic,
             "orifice coefficient d while compressing (s' > 0)"),
    NUM_WHEN("damping_rebound_nspm2", "N s^2/m^2", GE(0), damping_rebound_nspm2, "law", lg_oleo_polytropic,
             "orifice coefficient d while extending (s' < 0), usually larger"),
    NUM("seal_friction_n", "N", OPT, 0.0, GE(0), seal_friction_n, "Coulomb seal friction magnitude; 0 = none"),
    NUM("friction_velocity_mps", "m/s", OPT, 0.01, GT(0), friction_velocity_mps,
        "stroke rate over which the seal friction is smoothed (tanh)"),
    NUM("stop_stiffness_npm", "N/m", OPT, 5e7, GE(0), stop_stiffness_npm, "top-out and bottom-out stop spring"),
    NUM("stop_damping_nspm", "N s/m", OPT, 2e4, GE(0), stop_damping_nspm,
        "stop damper, acting only while inside a stop"),
};
#undef T
const lgSchema lg_oleo_schema = SCHEMA(lg_oleo_keys, LG_CHECK_OLEO);

#define T lgTyreDef
static const lgKey lg_tyre_keys[] = {
    ENUM("vertical", lg_tyre_laws, vertical,
         "vertical law: linear (stiffness_npm) or pressure (stiffness from inflation pressure and size, NASA TR R-64)"),
    NUM("radius_m", "m", REQ, 0, GT(0), radius_m, "unloaded outer radius"),
    NUM("width_m", "m", REQ, 0, GT(0), width_m, "section width"),
    NUM("damping_nspm", "N s/m", REQ, 0, GE(0), damping_nspm, "radial damping"),
    NUM_WHEN("stiffness_npm", "N/m", GT(0), stiffness_npm, "vertical", lg_tyre_linear, "radial stiffness"),
    NUM_WHEN("pressure_pa", "Pa", GT(0), pressure_pa, "vertical", lg_tyre_pressure, "inflation (gauge) pressure"),
    NUM("curve_b", "-", OPT, 10.0, GT(0), curve_b, "friction curve (Magic Formula) stiffness factor B"),
    NUM("curve_c", "-", OPT, 1.9, GT(0), curve_c, "friction curve shape factor C"),
    NUM("curve_e", "-", OPT, 0.97, LE(1), curve_e, "friction curve curvature factor E"),
    NUM("cornering_per_rad", "1/rad", OPT, 8.0, GT(0), cornering_per_rad,
        "lateral force slope per unit normal load at small slip angles"),
    NUM("rolling_resistance", "-", OPT, 0.02, GE(0), rolling_resistance,
        "rolling-resistance coefficient (force / normal load)"),
    NUM("low_speed_mps", "m/s", OPT, 0.5, GT(0), low_speed_mps,
        "below this ground speed the slip denominators use this speed, so slip stays finite at rest"),
    NUM("relaxation_per_diameter", "-", OPT, 0.55, GT(0), relaxation_per_diameter,
        "k_d of the lateral relaxation length L = k_d d (1 - c_delta delta / d), d the outer diameter: "
        "a size law, NOT Smiley & Horne's published relation (not retrieved; see docs/physics.md)"),
    NUM("relaxation_deflection_factor", "-", OPT, 0.55, CLOSED(0, 10), relaxation_deflection_factor,
        "c_delta of that law: how the length falls with the vertical deflection delta"),
    {.name = "bottoming_deflection_m", .kind = K_NUM, .flags = OPT, .unit = "m", .range = GT(0),
     .offset = offsetof(T, bottoming_deflection_m), .def_text = "0.6 x width_m (0.7 of a section height of 0.85 width)",
     .rule = "< radius_m",
     .doc = "deflection beyond which the rim bears on the ground through the tyre (bottoming)"},
    NUM("rim_stiffness_npm", "N/m", OPT, 2.0e7, GT(0), rim_stiffness_npm,
        "stiffness added beyond the bottoming deflection (the rim through the folded tyre)"),
    NUM("rim_damping_nspm", "N s/m", OPT, 7.0e3, GE(0), rim_damping_nspm, "damping of the rim while bottomed"),
    NUM("longitudinal_relaxation_m", "m", OPT, 0.1, GT(0), longitudinal_relaxation_m,
        "rolling distance over which the longitudinal slip builds up (transient slip)"),
    /* the aligning moment (issue 12): M = t F_y about the contact normal */
    NUM("pneumatic_trail_m", "m", OPT, 0.0, GE(0), pneumatic_trail_m,
        "pneumatic trail t: the lateral force acts t behind the contact centre (aligning moment t F_y); "
        "0 = from pneumatic_trail_per_half_length"),
    NUM("pneumatic_trail_per_half_length", "-", OPT, 1.0 / 3.0, CLOSED(0, 1), pneumatic_trail_per_half_length,
        "t = this x the contact half-length a = sqrt(2 R delta - delta^2) when pneumatic_trail_m = 0 (default 1/3: "
        "the brush model's small-slip trail, Pacejka, Tire and Vehicle Dynamics, ch. 3); 0 with pneumatic_trail_m = 0: "
        "no aligning moment"),
};
#undef T
const lgSchema lg_tyre_schema = SCHEMA(lg_tyre_keys, LG_CHECK_NONE);

#define T lgWheelDef
static const lgKey lg_wheel_keys[] = {
    NUM("mass_kg", "kg", REQ, 0, GT(0), mass_kg, "wheel mass"),
    NUM("spin_inertia_kgm2", "kg m^2", REQ, 0, GT(0), spin_inertia_kgm2, "wheel inertia about the axle"),
};
#undef T
static const lgSchema lg_wheel_schema = SCHEMA(lg_wheel_keys, LG_CHECK_NONE);

#define T lgBrakeDef
static const lgKey lg_brake_keys[] = {
    NUM("piston_area_m2", "m^2", REQ, 0, GT(0), piston_area_m2, "total piston area per friction face"),
    NUM("pad_friction", "-", REQ, 0, OPEN_CLOSED(0, 1.5), pad_friction, "pad-disc friction coefficient"),
    NUM("mean_radius_m", "m", REQ, 0, GT(0), mean_radius_m, "mean friction radius of the disc"),
    INT("friction_faces", REQ, 0, CLOSED(1, 32), friction_faces, "number of rubbing faces"),
    NUM("max_pressure_pa", "Pa", REQ, 0, GT(0), max_pressure_pa, "brake pressure at full pedal"),
    NUM("lag_s", "s", OPT, 0.05, GT(0), lag_s, "time constant of the first-order hydraulic lag of the pressure"),
};
#undef T
static const lgSchema lg_brake_schema = SCHEMA(lg_brake_keys, LG_CHECK_BRAKE);

#define T lgSteeringDef
static const lgKey lg_steering_keys[] = {
    ENUM("mode", lg_steering_modes, mode,
         "fixed (no swivel), steered (follows the scenario's steering command) or castoring (free, shimmy-damped)"),
    NUM("max_angle_deg", "deg", OPT, 60.0, OPEN(0, 180), max_angle_deg, "steering angle limit either side"),
    NUM("rate_dps", "deg/s", OPT, 30.0, GT(0), rate_dps, "steering actuator rate limit"),
    NUM("torque_nm", "N m", OPT, 5000.0, GT(0), torque_nm, "steering actuator torque limit"),
    NUM("damping_nmsprad", "N m s/rad", OPT, 200.0, GE(0), damping_nmsprad, "castoring shimmy damper"),
    NUM_RULE("trail_m", "m", OPT, 0.0, GE(0), trail_m, "> 0 when mode = castoring",
             "axle behind the swivel axis (mechanical trail)"),
    NUM("fork_mass_kg", "kg", OPT, 20.0, GT(0), fork_mass_kg, "fork mass"),
    NUM("fork_inertia_kgm2", "kg m^2", OPT, 1.0, GT(0), fork_inertia_kgm2, "fork inertia about the swivel axis"),
    /* swivel compliance, free play and the shimmy damper's law (issue 12; laws/lg_swivel.h) */
    NUM("torsion_stiffness_nmprad", "N m/rad", OPT, 0.0, GE(0), torsion_stiffness_nmprad,
        "torque link / steering torsional stiffness about the swivel axis, about 0 (castoring) or the steering "
        "actuator's angle (steered); 0 = none: steered rigidly by the motor, or castoring freely"),
    NUM("torsion_damping_nmsprad", "N m s/rad", OPT, 0.0, GE(0), torsion_damping_nmsprad,
        "the torque link's own damping, acting while it is engaged (outside the free play)"),
    NUM("free_play_deg", "deg", OPT, 0.0, CLOSED(0, 20), free_play_deg,
        "free play of the torque link: a dead band of this total width about the link's zero"),
    NUM("free_play_smoothing_deg", "deg", OPT, 0.05, GE(0), free_play_smoothing_deg,
        "width of the stiffness ramp centred on each edge of the free play (clamped to free_play_deg)"),
    {.name = "damper_law", .kind = K_ENUM, .flags = OPT, .unit = "-", .names = lg_swivel_damper_laws, .def = 0,
     .offset = offsetof(T, damper_law), .def_text = "linear",
     .doc = "shimmy damper: linear (damping_nmsprad, N m s/rad) or orifice (damper_orifice_nms2prad2)"},
    NUM("damper_orifice_nms2prad2", "N m s^2/rad^2", OPT, 0.0, GE(0), damper_orifice_nms2prad2,
        "orifice shimmy damper M = -c theta' abs(theta') (damper_law = orifice)"),
};
#undef T
static const lgSchema lg_steering_schema = SCHEMA(lg_steering_keys, LG_CHECK_STEERING);

#define T lgAllowablesDef
static const lgKey lg_allowables_keys[] = {
    NUM("vertical_n", "N", OPT, 0.0, GE(0), vertical_n, "allowable limit vertical load at the axle; 0 = none given"),
    NUM("drag_n", "N", OPT, 0.0, GE(0), drag_n, "allowable limit drag (fore-aft) load at the axle; 0 = none given"),
    NUM("side_n", "N", OPT, 0.0, GE(0), side_n, "allowable limit side load at the axle; 0 = none given"),
    NUM("bearing_n", "N", OPT, 0.0, GE(0), bearing_n, "allowable limit strut-to-airframe hinge load; 0 = none given"),
    NUM("side_stay_n", "N", OPT, 0.0, GE(0), side_stay_n,
        "allowable limit side-stay load at its airframe joint; 0 = none given"),
    NUM("actuator_n", "N", OPT, 0.0, GE(0), actuator_n, "allowable limit actuator force (either sign); 0 = none given"),
    NUM("lock_n", "N", OPT, 0.0, GE(0), lock_n, "allowable limit down-lock load; 0 = none given"),
    NUM("oleo_n", "N", OPT, 0.0, GE(0), oleo_n, "allowable limit oleo force; 0 = none given"),
    NUM("torque_link_nm", "N m", OPT, 0.0, GE(0), torque_link_nm,
        "allowable limit torsion of the torque link about the strut axis (either sign); 0 = none given"),
};
#undef T
static const lgSchema lg_allowables_schema = SCHEMA(lg_allowables_keys, LG_CHECK_NONE);

#define T lgGearDef
static const lgKey lg_extension_keys[] = {
    NUM("length_m", "m", REQ, 0, GT(0), extension_length_m, "axle below the strut's lower end at zero stroke"),
    NUM("mass_kg", "kg", REQ, 0, GT(0), extension_mass_kg, "sprung-extension (piston and axle) mass"),
};
static const lgSchema lg_extension_schema = SCHEMA(lg_extension_keys, LG_CHECK_NONE);

static const lgKey lg_lock_keys[] = {
    NUM("capacity_n", "N", REQ, 0, GT(0), lock.capacity_n,
        "breaking load along the lock link that the lock spring resists (over centre); beyond it the lock unlocks"),
    NUM("arm_m", "m", REQ, 0, GT(0), lock_arm_m,
        "lever arm of the lock link about the knee axis: the lock load is the knee's breaking moment (the knee "
        "hinge's constraint moment that resists folding) divided by it"),
    NUM("unlock_travel_s", "s", OPT, 0.05, GE(0), lock.unlock_travel_s,
        "time from breaking (or a commanded unlock) to fully unlocked: from the break the lock carries no load, and "
        "it cannot re-engage before this has passed"),
    NUM("unlock_actuator_force_n", "N", OPT, 0.0, GE(0), lock.unlock_actuator_force_n,
        "unlock actuator pull, taken off capacity_n while an unlock is commanded; >= capacity_n unlocks at any load"),
    BOOL("relock", 1, lock.relock,
         "re-engage when the knee is back at its deployed angle with no unlock commanded (how a gear locks down)"),
};
static const lgSchema lg_lock_schema = SCHEMA(lg_lock_keys, LG_CHECK_LOCK);

static const lgKey lg_side_stay_keys[] = {
    NUM_RULE("strut_attach_m", "m", REQ, 0, GT(0), stay_strut_attach_m, "<= strut.length_m",
             "where the lower link joins the strut: distance along the strut from its hinge"),
    VEC("airframe_hinge_m", "m", REQ, stay_airframe_hinge_m, "stay-airframe hinge, body axes"),
    GROUP("upper", REQ, lg_link_schema, stay_upper, NULL, "upper link, from the airframe hinge to the knee"),
    GROUP("lower", REQ, lg_link_schema, stay_lower, NULL, "lower link, from the knee to the strut"),
    BOOL("knee_toward_strut_hinge", 1, knee_toward_strut_hinge,
         "which of the two knee positions the linkage is assembled in: true = the one toward the strut hinge"),
    GROUP_SAME("lock", OPT, lg_lock_schema, "no lock (the knee's one-sided deployed stop and the actuator hold the gear)",
               "down-lock at the knee: while locked the knee is held at its deployed angle both ways"),
};
static const lgSchema lg_side_stay_schema = SCHEMA(lg_side_stay_keys, LG_CHECK_SIDE_STAY);

#define HYD lg_actuator_hydraulic
static const lgKey lg_actuator_keys[] = {
    {.name = "law", .kind = K_ENUM, .flags = OPT, .unit = "-", .names = lg_actuator_laws, .def = lg_actuator_constant,
     .offset = offsetof(T, actuator_law), .def_text = "constant",
     .doc = "force law: constant (force_n, the HL-20 paper's) or hydraulic (a double-acting jack with chamber "
            "pressures, orifices, relief and cushions, commanded by the scenario's gear_commands)"},
    ENUM_RULE("attach", lg_attach_names, actuator_attach, "knee needs type = four_bar",
              "where the actuator's gear end is: on the strut, or on the side stay's knee"),
    VEC("airframe_point_m", "m", REQ, actuator_airframe_point_m, "actuator end on the airframe, body axes"),
    NUM_WHEN_RULE("strut_attach_m", "m", GT(0), actuator_strut_attach_m, "attach", lg_attach_strut,
                  "<= strut.length_m", "actuator end on the strut: distance along the strut from its hinge"),
    NUM_WHEN("force_n", "N", GE(0), actuator_force_n, "law", lg_actuator_constant,
             "constant actuator force; > 0 pushes the two ends apart"),
    NUM_WHEN("piston_area_m2", "m^2", GT(0), jack.piston_area_m2, "law", HYD, "head-side (bore) area A_h"),
    NUM_WHEN_RULE("rod_area_m2", "m^2", GT(0), jack.rod_area_m2, "law", HYD, "< piston_area_m2",
                  "rod area A_r; the annulus area is A_h - A_r"),
    NUM_WHEN("stroke_m", "m", GT(0), jack.stroke_m, "law", HYD,
             "stroke: the extension x runs from 0 (fully retracted) to stroke_m (fully extended)"),
    NUM_WHEN("head_dead_volume_m3", "m^3", GT(0), jack.head_dead_volume_m3, "law", HYD,
             "head chamber volume at x = 0, with its line to the valve"),
    NUM_WHEN("annulus_dead_volume_m3", "m^3", GT(0), jack.annulus_dead_volume_m3, "law", HYD,
             "annulus chamber volume at x = stroke_m, with its line to the valve"),
    NUM_WHEN("supply_pressure_pa", "Pa", GT(0), jack.supply_pressure_pa, "law", HYD, "supply pressure p_s (gauge)"),
    NUM_WHEN_RULE("return_pressure_pa", "Pa", GE(0), jack.return_pressure_pa, "law", HYD, "< supply_pressure_pa",
                  "return pressure p_r (gauge)"),
    NUM_WHEN_RULE("relief_pressure_pa", "Pa", GT(0), jack.relief_pressure_pa, "law", HYD, "> supply_pressure_pa",
                  "chamber relief setting: a chamber's pressure is capped there (gauge)"),
    NUM_WHEN("port_area_m2", "m^2", GT(0), jack.port_area_m2, "law", HYD,
             "valve port (restrictor) area of each path, a sharp-edged orifice Q = Cd A sqrt(2 dp / rho)"),
    NUM_WHEN_OPT("bulk_modulus_pa", "Pa", 1.5e9, GT(0), jack.bulk_modulus_pa, "law", HYD,
                 "effective bulk modulus of the fluid column (fluid, hoses, entrained air); MIL-PRF-5606 is about "
                 "1.4 to 1.7 GPa"),
    NUM_WHEN_OPT("fluid_density_kgpm3", "kg/m^3", 850.0, GT(0), jack.fluid_density_kgpm3, "law", HYD,
                 "fluid density (MIL-PRF-5606 at room temperature)"),
    NUM_WHEN_OPT("discharge_coefficient", "-", 0.61, OPEN_CLOSED(0, 1), jack.discharge_coefficient, "law", HYD,
                 "discharge coefficient Cd of the orifices (sharp-edged, high Reynolds number)"),
    NUM_WHEN_OPT_RULE("cushion_length_m", "m", 0.0, GE(0), jack.cushion_length_m, "law", HYD, "< stroke_m",
                      "travel at each end of stroke over which the outflow cushion closes linearly from port_area_m2 "
                      "to cushion_area_m2; 0 = no cushions"),
    NUM_WHEN_OPT_RULE("cushion_area_m2", "m^2", 0.0, GE(0), jack.cushion_area_m2, "law", HYD,
                      "> 0 and < port_area_m2 when cushion_length_m > 0",
                      "flow area the cushion leaves at the very end of stroke"),
    {.name = "retracted_length_m", .kind = K_NUM, .flags = OPT, .unit = "m", .range = GT(0),
     .offset = offsetof(T, actuator_retracted_length_m), .when = "law", .when_mask = BIT(HYD),
     .def_text = "the jack at its end of stroke when the gear is deployed: the deployed distance between the ends "
                 "less stroke_m if the jack lengthens to deploy the gear, the deployed distance if it shortens",
     .doc = "distance between the jack's two ends at x = 0; the extension is that distance less this"},
};
#undef HYD
static const lgSchema lg_actuator_schema = SCHEMA(lg_actuator_keys, LG_CHECK_ACTUATOR);

static const lgKey lg_deployed_stop_keys[] = {
    NUM("stiffness_nmprad", "N m/rad", OPT, 1.0e7, GT(0), deployed_stop_stiffness_nmprad,
        "stiffness of the deployed stop (applied implicitly by ODE): at the side stay's knee of a four_bar gear "
        "(the knee cannot straighten past deployed), at the strut hinge of a single_bar gear"),
    NUM("damping_nmsprad", "N m s/rad", OPT, 2.0e5, GE(0), deployed_stop_damping_nmsprad,
        "damping of that stop"),
};
static const lgSchema lg_deployed_stop_schema = SCHEMA(lg_deployed_stop_keys, LG_CHECK_NONE);

static const lgKey lg_strut_bending_keys[] = {
    NUM("stiffness_nmprad", "N m/rad", REQ, 0, GT(0), strut_bending_stiffness_nmprad,
        "the strut's bending out of its fold plane (fore-aft for a gear folding sideways) as a rotational "
        "spring at the strut hinge: e.g. 3 E I / L of a cantilever strut, referred to the hinge"),
    NUM("damping_nmsprad", "N m s/rad", OPT, 0.0, GE(0), strut_bending_damping_nmsprad, "damping of that spring"),
};
static const lgSchema lg_strut_bending_schema = SCHEMA(lg_strut_bending_keys, LG_CHECK_NONE);

/* Order matters: type before side_stay/actuator, strut before the attach points. */
static const lgKey lg_gear_keys[] = {
    ENUM("type", lg_gear_types, type,
         "four_bar (strut braced by a two-link side stay, folds sideways) or single_bar (strut held by its actuator)"),
    VEC("hinge_m", "m", REQ, hinge_m, "strut-airframe hinge, body axes; the deployed strut hangs straight down (+z)"),
    {.name = "fold_direction", .kind = K_VEC3, .flags = REQ | UNIT_VEC, .unit = "-",
     .offset = offsetof(T, fold_direction),
     .doc = "direction (body axes) in which the strut's lower end moves when the gear folds"},
    GROUP("strut", REQ, lg_link_schema, strut, NULL, "the strut: a box-section link hinged to the airframe"),
    GROUP_SAME("extension", REQ, lg_extension_schema, NULL,
               "the sprung extension (piston and axle) sliding in the strut"),
    GROUP_SAME_WHEN("side_stay", lg_side_stay_schema, "type", lg_gear_four_bar,
                    "the side stay: two links in sequence from the strut to a second airframe hinge"),
    GROUP_SAME("actuator", REQ, lg_actuator_schema, NULL,
               "actuator between an airframe point and the strut or the knee: a constant force or a hydraulic jack"),
    GROUP_SAME("deployed_stop", OPT, lg_deployed_stop_schema, "the keys' defaults",
               "the stop that holds the deployed position: at the knee (four_bar) or the strut hinge (single_bar)"),
    {.name = "stowed_angle_deg", .kind = K_NUM, .flags = OPT, .unit = "deg", .range = OPEN(0, 170),
     .offset = offsetof(T, stowed_angle_deg), .def_text = "no up-stop",
     .doc = "the stowed position: an up-stop at the strut hinge at this strut angle from deployed, a stiff "
            "spring-damper applied implicitly with the deployed_stop's stiffness and damping"},
    GROUP_SAME("strut_bending", OPT, lg_strut_bending_schema, "a rigid strut (a hinge at the strut's root)",
               "the strut's bending compliance out of its fold plane (spin-up and spring-back, gear walk)"),
    GROUP("oleo", REQ, lg_oleo_schema, oleo, NULL, "oleo-pneumatic shock absorber between strut and extension"),
    GROUP("wheel", REQ, lg_wheel_schema, wheel, NULL, "the wheel on the axle"),
    GROUP("tyre", REQ, lg_tyre_schema, tyre, NULL,
          "tyre: vertical spring-damper, slip-ratio longitudinal and slip-angle lateral forces, rolling resistance"),
    GROUP("brake", OPT, lg_brake_schema, brake, "no brake",
          "wheel brake: torque = pressure * piston_area_m2 * pad_friction * mean_radius_m * friction_faces"),
    GROUP("steering", OPT, lg_steering_schema, steering, "mode = fixed (no swivel)",
          "swivel about the strut axis between the extension and a fork carrying the axle"),
    GROUP("allowables", OPT, lg_allowables_schema, allowables, "none",
          "the gear's allowable limit loads: `lgsim loads` states the margins of safety against them (at limit and "
          "at ultimate, 1.5 x limit)"),
};
#undef T
const lgSchema lg_gear_schema = LIST_SCHEMA(lg_gear_keys, LG_CHECK_NONE, lgGearDef, LG_MAX_GEARS);

#define T lgContactPointDef
static const lgKey lg_contact_keys[] = {
    STR("name", name, "point name (summary.json's belly_strike.point)"),
    VEC("position_m", "m", REQ, position_m, "point, body axes"),
};
#undef T
static const lgSchema lg_contact_schema =
    LIST_SCHEMA(lg_contact_keys, LG_CHECK_NONE, lgContactPointDef, LG_MAX_CONTACT_POINTS);

#define T lgAirframeDef
static const lgKey lg_inertia_keys[] = {
    NUM("ixx_kgm2", "kg m^2", REQ, 0, GT(0), ixx_kgm2, "roll inertia about the CG"),
    NUM("iyy_kgm2", "kg m^2", REQ, 0, GT(0), iyy_kgm2, "pitch inertia about the CG"),
    NUM("izz_kgm2", "kg m^2", REQ, 0, GT(0), izz_kgm2, "yaw inertia about the CG"),
    NUM("ixz_kgm2", "kg m^2", OPT, 0.0, ANY, ixz_kgm2, "product of inertia Ixz"),
};
static const lgSchema lg_inertia_schema = SCHEMA(lg_inertia_keys, LG_CHECK_INERTIA);

#undef T
#define T lgAeroDef
static const lgKey lg_aero_keys[] = {
    NUM("reference_area_m2", "m^2", REQ, 0, GT(0), reference_area_m2, "reference area S"),
    NUM("span_m", "m", REQ, 0, GT(0), span_m, "reference span b (roll and yaw moments, p b / 2V, r b / 2V)"),
    NUM("chord_m", "m", REQ, 0, GT(0), chord_m, "reference length c (pitching moment, q c / 2V)"),
    NUM("lift_0", "-", REQ, 0, ANY, lift_0, "lift coefficient CL at alpha = 0"),
    NUM("lift_alpha_per_rad", "1/rad", REQ, 0, GT(0), lift_alpha_per_rad, "lift-curve slope dCL/dalpha"),
    NUM("drag_0", "-", REQ, 0, GE(0), drag_0, "drag coefficient at zero lift, CD0 in CD = CD0 + k CL^2"),
    NUM("drag_lift2", "-", OPT, 0.0, GE(0), drag_lift2,
        "induced-drag factor k in CD = CD0 + k CL^2 (CL the data's, without the lift scale)"),
    NUM("side_beta_per_rad", "1/rad", OPT, 0.0, ANY, side_beta_per_rad,
        "side-force derivative CY_beta (beta > 0: the wind from the right); 0 = not modelled"),
    NUM("roll_beta_per_rad", "1/rad", OPT, 0.0, ANY, roll_beta_per_rad,
        "rolling-moment derivative Cl_beta (dihedral effect, < 0 rolls away from the wind); 0 = not modelled"),
    NUM("roll_p", "-", OPT, 0.0, ANY, roll_p, "roll damping Cl_p, per unit p b / 2V; 0 = not modelled"),
    NUM("pitch_0", "-", OPT, 0.0, ANY, pitch_0, "pitching-moment coefficient Cm at alpha = 0, about moment_reference_m"),
    NUM("pitch_alpha_per_rad", "1/rad", OPT, 0.0, ANY, pitch_alpha_per_rad, "pitch stiffness Cm_alpha"),
    NUM("pitch_q", "-", OPT, 0.0, ANY, pitch_q, "pitch damping Cm_q, per unit q c / 2V; 0 = not modelled"),
    NUM("yaw_beta_per_rad", "1/rad", OPT, 0.0, ANY, yaw_beta_per_rad,
        "yawing-moment derivative Cn_beta (> 0 turns the nose into the wind); 0 = not modelled"),
    NUM("yaw_r", "-", OPT, 0.0, ANY, yaw_r, "yaw damping Cn_r, per unit r b / 2V; 0 = not modelled"),
    VEC("moment_reference_m", "m", OPT, moment_reference_m,
        "the data's moment reference point from the CG, body axes; the moments are moved to the CG"),
    VEC("scaled_lift_point_m", "m", OPT, scaled_lift_point_m,
        "where the lift that environment.lift's scaling adds to the data's lift acts, from the CG, body axes; "
        "[0, 0, 0]: through the CG (the pitching moment stays the data's)"),
};
#undef T
static const lgSchema lg_aero_schema = SCHEMA(lg_aero_keys, LG_CHECK_AERO);

#define T lgLiftingSurfaceShapeDef
static const lgKey lg_wing_shape_keys[] = {
    NUM("span_m", "m", REQ, 0, GT(0), span_m, "tip to tip"),
    NUM("root_chord_m", "m", REQ, 0, GT(0), root_chord_m, "chord at the centreline"),
    NUM("tip_chord_m", "m", REQ, 0, GE(0), tip_chord_m, "chord at the tips"),
    NUM("sweep_deg", "deg", OPT, 0.0, OPEN(-80, 80), sweep_deg, "leading-edge sweep, + back"),
    NUM("root_x_m", "m", REQ, 0, ANY, root_x_m, "the root chord's leading edge, body x"),
    NUM("z_m", "m", OPT, 0.0, ANY, z_m, "the root chord's height, body z (+ down)"),
    NUM("dihedral_deg", "deg", OPT, 0.0, OPEN(-60, 60), dihedral_deg, "+ tips up"),
};
static const lgKey lg_fin_shape_keys[] = {
    NUM("height_m", "m", REQ, 0, GT(0), span_m, "root to tip"),
    NUM("root_chord_m", "m", REQ, 0, GT(0), root_chord_m, "chord at the root"),
    NUM("tip_chord_m", "m", REQ, 0, GE(0), tip_chord_m, "chord at the tip"),
    NUM("sweep_deg", "deg", OPT, 0.0, OPEN(-80, 80), sweep_deg, "leading-edge sweep, + back"),
    NUM("root_x_m", "m", REQ, 0, ANY, root_x_m, "the root chord's leading edge, body x"),
    NUM("y_m", "m", OPT, 0.0, GE(0), y_m, "a pair: each root's distance off the centreline"),
    NUM("z_m", "m", OPT, 0.0, ANY, z_m, "the root chord's height, body z (+ down)"),
    NUM("cant_deg", "deg", OPT, 0.0, OPEN(-60, 60), dihedral_deg, "cant from the vertical, + tip outboard"),
    INT("count", OPT, 1, CLOSED(1, 2), count, "1 on the centreline, 2 a pair at +-y_m"),
};
#undef T
static const lgSchema lg_wing_shape_schema = SCHEMA(lg_wing_shape_keys, LG_CHECK_SURFACE_SHAPE);
static const lgSchema lg_fin_shape_schema = SCHEMA(lg_fin_shape_keys, LG_CHECK_SURFACE_SHAPE);

#define T lgAirframeShapeDef
static const lgKey lg_fuselage_shape_keys[] = {
    NUM("length_m", "m", REQ, 0, GT(0), fuselage_length_m, "nose to tail"),
    NUM("diameter_m", "m", REQ, 0, GT(0), fuselage_diameter_m, "largest diameter"),
    NUM("nose_x_m", "m", REQ, 0, ANY, fuselage_nose_x_m, "the nose tip, body x"),
};
static const lgSchema lg_fuselage_shape_schema = SCHEMA(lg_fuselage_shape_keys, LG_CHECK_NONE);
static const lgKey lg_shape_keys[] = {
    {.name = "mesh_file", .kind = K_STR, .flags = OPT | NOSTORE, .unit = "-", /* resolved by lg_check_shape */
     .doc = "a Wavefront OBJ mesh of the airframe (v and f records, usemtl colours from an mtllib's Kd), body axes "
            "(x forward, y right, z down), m, about the reference point; path relative to the model file's folder",
     .rule = "a readable file; not together with fuselage, wing or tails", .def_text = "none: the parametric body"},
    GROUP_SAME("fuselage", OPT, lg_fuselage_shape_schema, "none",
               "a body of revolution; needed without mesh_file"),
    GROUP("wing", OPT, lg_wing_shape_schema, wing, "none", "the wing"),
    GROUP("horizontal_tail", OPT, lg_wing_shape_schema, horizontal_tail, "none", "the tailplane"),
    GROUP("vertical_tail", OPT, lg_fin_shape_schema, vertical_tail, "none", "the fin (or a pair)"),
};
#undef T
static const lgSchema lg_shape_schema = SCHEMA(lg_shape_keys, LG_CHECK_SHAPE);

#define T lgAirframeDef
static const lgKey lg_airframe_keys[] = {
    NUM("mass_kg", "kg", REQ, 0, GT(0), mass_kg,
        "the whole vehicle's mass, gear included: the airframe body gets what the gear bodies leave (a drop test's "
        "carriage has drop_test.carriage_mass_kg)"),
    GROUP_SAME("inertia", REQ, lg_inertia_schema, NULL,
               "the whole vehicle's inertia tensor about its CG (the body-axes origin), body axes; the airframe body "
               "gets what the gear bodies leave"),
    NUM_RULE("drag_area_m2", "m^2", OPT, 0.0, GE(0), drag_area_m2, "not with aero",
             "drag area Cd S for the drag 1/2 rho V^2 Cd S along the relative wind (a model without aero)"),
    GROUP("aero", OPT, lg_aero_schema, aero,
          "none: lift from environment.lift perpendicular to the relative wind in the plane of symmetry, drag "
          "from drag_area_m2, no aerodynamic moments",
          "aerodynamic coefficients in wind axes (lift, drag, side force, roll/pitch/yaw moments with damping); "
          "lift scaled so that lift = environment.lift.fraction x weight at the reference state"),
    LIST("contact_points", lg_contact_schema, contact_points, contact_point_count,
         "airframe points that can strike the ground (a belly strike)"),
    GROUP("shape", OPT, lg_shape_schema, shape,
          "a fuselage spanning the contact points, with a wing over their span",
          "how frames draw the airframe (no effect on the dynamics): a mesh file, or a fuselage, wing and tails "
          "from their dimensions"),
};
#undef T
static const lgSchema lg_airframe_schema = SCHEMA(lg_airframe_keys, LG_CHECK_AIRFRAME);

#define T lgHookDef
static const lgKey lg_hook_keys[] = {
    VEC("point_m", "m", REQ, point_m, "hook point (extended), body axes: what catches the pendant"),
    VEC("pivot_m", "m", REQ, pivot_m,
        "hook arm's pivot on the airframe, body axes: where the cable tension acts, toward the catch point"),
};
#undef T
static const lgSchema lg_hook_schema = SCHEMA(lg_hook_keys, LG_CHECK_HOOK);

#define T lgLoadsDataDef
static const lgKey lg_loads_data_keys[] = {
    NUM("landing_mass_kg", "kg", REQ, 0, GT(0), landing_mass_kg,
        "design landing mass (14 CFR 25.473: the 10 ft/s landings, the 12 ft/s reserve-energy drop)"),
    NUM("takeoff_mass_kg", "kg", REQ, 0, GT(0), takeoff_mass_kg, "design take-off mass (25.473: the 6 ft/s landings)"),
    NUM("ramp_mass_kg", "kg", OPT, 0.0, GE(0), ramp_mass_kg,
        "design ramp mass (25.493 braked roll at load factor 1.0); 0 = takeoff_mass_kg"),
    NUM("vl1_mps", "m/s", REQ, 0, GT(0), vl1_mps, "V_L1 of 25.473: the lowest touchdown ground speed of the landing cases"),
    NUM_RULE("vl2_mps", "m/s", REQ, 0, GT(0), vl2_mps, ">= vl1_mps",
             "V_L2 of 25.473: the landing cases run up to 1.25 V_L2"),
    NUM("tail_down_pitch_deg", "deg", OPT, 0.0, CLOSED(0, 45), tail_down_pitch_deg,
        "25.481 tail-down attitude (the stalling angle); 0 = the largest pitch that keeps every airframe contact "
        "point clear with the mains on the ground"),
};
#undef T
static const lgSchema lg_loads_data_schema = SCHEMA(lg_loads_data_keys, LG_CHECK_LOADS_DATA);

#define T lgModelDef
static const lgKey lg_model_keys[] = {
    STR("name", name, "model name (summary.json's model)"),
    NUM("collapse_angle_deg", "deg", REQ, 0, OPEN(0, 180), collapse_angle_deg,
        "a strut swung beyond this angle from deployed counts as collapsed"),
    GROUP("airframe", REQ, lg_airframe_schema, airframe, NULL, "the airframe: one rigid body, origin at its CG"),
    GROUP("hook", OPT, lg_hook_schema, hook, "no hook", "tailhook (needed by a scenario's arresting_gear)"),
    GROUP("loads", OPT, lg_loads_data_schema, loads, "none (`lgsim loads` needs it)",
          "design weights and speeds of the ground-load cases (14 CFR 25 Subpart C): `lgsim loads` reads them, a run "
          "does not"),
    {.name = "gears", .kind = K_GEARS, .flags = REQ, .unit = "-", .sub = &lg_gear_schema,
     .offset = offsetof(T, gears), .count_offset = offsetof(T, gear_count),
     .doc = "one group per gear; the group's name is the gear's name (in outputs and paths); file order is kept"},
};
#undef T
const lgSchema lg_model_schema = SCHEMA(lg_model_keys, LG_CHECK_NONE);

#define T lgInitialDef
static const lgKey lg_initial_keys[] = {
    NUM("gear_height_m", "m", REQ, 0, GE(0), gear_height_m, "lowest tyre bottom above the surface at t = 0"),
    /* the initial speeds and rates are bounded by what a run can give (its speed limit is 400 m/s, exit 3):
     * an absurd value is bad input (exit 2, the --set named), not a run that fails at its first step */
    NUM("speed_mps", "m/s", REQ, 0, CLOSED(0, 400), speed_mps,
        "horizontal ground speed, along the ground track yaw_deg - crab_deg"),
    NUM("sink_rate_mps", "m/s", REQ, 0, CLOSED(-400, 400), sink_rate_mps, "downward speed, > 0 descending"),
    NUM("roll_deg", "deg", OPT, 0.0, OPEN(-90, 90), roll_deg, "roll attitude, + right wing down"),
    NUM("pitch_deg", "deg", OPT, 0.0, OPEN(-90, 90), pitch_deg, "pitch attitude, + nose up"),
    NUM("yaw_deg", "deg", OPT, 0.0, ANY, yaw_deg, "heading, from earth x"),
    NUM("crab_deg", "deg", OPT, 0.0, OPEN(-90, 90), crab_deg,
        "crab angle: heading minus ground track, + nose right of the track (the ground velocity is along "
        "yaw_deg - crab_deg)"),
    NUM("roll_rate_dps", "deg/s", OPT, 0.0, CLOSED(-3600, 3600), roll_rate_dps, "body roll rate p"),
    NUM("pitch_rate_dps", "deg/s", OPT, 0.0, CLOSED(-3600, 3600), pitch_rate_dps, "body pitch rate q"),
    NUM("yaw_rate_dps", "deg/s", OPT, 0.0, CLOSED(-3600, 3600), yaw_rate_dps, "body yaw rate r"),
    BOOL("wheels_spinning", 0, wheels_spinning, "true: the wheels start at rolling speed; false: at rest"),
    NUM("swivel_deg", "deg", OPT, 0.0, OPEN(-30, 30), swivel_deg,
        "swivel kick: every swivelling gear's fork and wheel start turned by this angle about the swivel axis "
        "(+ wheel to the right), released at swivel_release_s"),
    NUM("swivel_release_s", "s", OPT, 0.0, GE(0), swivel_release_s,
        "the kicked forks are held at swivel_deg (their swivel locked) until this time, e.g. while the airframe "
        "settles on its tyres, then released"),
};
#undef T
static const lgSchema lg_initial_schema = SCHEMA(lg_initial_keys, LG_CHECK_NONE);

#define T lgEnvironmentDef
static const lgKey lg_surface_keys[] = {
    NUM("friction", "-", REQ, 0, GE(0), surface_friction,
        "peak tyre-surface friction coefficient (outside any patch)"),
};
static const lgSchema lg_surface_schema = SCHEMA(lg_surface_keys, LG_CHECK_NONE);

static const lgKey lg_lift_keys[] = {
    NUM("fraction", "-", OPT, 1.0, CLOSED(0, 1.5), lift_fraction,
        "lift = fraction * weight at the reference state (reference_alpha_deg, reference airspeed) (FAR 25.473: "
        "1.0); with the model's airframe.aero, the data's lift coefficient is scaled to give it there"),
    NUM("reference_speed_mps", "m/s", OPT, 0.0, GE(0), lift_reference_speed_mps,
        "with airframe.aero: the reference airspeed (0: the initial airspeed, the ground velocity along the track less the wind); "
        "without: > 0 lift scales with (airspeed / this)^2, capped at 1; 0: no speed effect"),
    NUM("reference_alpha_deg", "deg", OPT, 0.0, OPEN(-90, 90), lift_reference_alpha_deg,
        "angle of attack at which lift = fraction * weight"),
    NUM_RULE("zero_lift_alpha_deg", "deg", OPT, 0.0, OPEN(-90, 90), lift_zero_alpha_deg,
             "not with a model's airframe.aero (its lift_0 and lift_alpha_per_rad give the zero-lift angle)",
             "zero-lift angle of attack: lift scales with (alpha - this) / (reference_alpha_deg - this), within "
             "0..1; equal to reference_alpha_deg: no alpha effect"),
    {.name = "scaled", .kind = K_BOOL, .flags = OPT, .unit = "-", .def = 1, .offset = offsetof(T, lift_scaled),
     .rule = "false needs a model's airframe.aero",
     .doc = "with the model's airframe.aero: true scales the data's lift coefficient so that lift = fraction * "
            "weight at the reference state; false keeps the data's own lift (fraction and the reference keys "
            "unused)"},
    BOOL("constant", 0, lift_constant,
         "true: lift = fraction * weight at every instant, perpendicular to the relative wind in the plane of "
         "symmetry, whatever the airspeed and the angle of attack (the design assumption of the 14 CFR 25.473 landing "
         "cases); with airframe.aero it replaces the data's lift (their drag, side force and moments stay); the "
         "reference keys and scaled are then unused"),
};
static const lgSchema lg_lift_schema = SCHEMA(lg_lift_keys, LG_CHECK_LIFT);

static const lgKey lg_gust_keys[] = {
    NUM("roll_moment_nm", "N m", REQ, 0, ANY, gust_roll_moment_nm,
        "roll moment about body x during the pulse, + rolls the right wing down"),
    NUM("start_s", "s", REQ, 0, GE(0), gust_start_s, "pulse start time"),
    NUM("duration_s", "s", REQ, 0, GT(0), gust_duration_s, "pulse length"),
};
static const lgSchema lg_gust_schema = SCHEMA(lg_gust_keys, LG_CHECK_NONE);

static const lgKey lg_wind_keys[] = {
    NUM("speed_mps", "m/s", REQ, 0, GE(0), wind_speed_mps, "wind speed over the ground"),
    NUM("from_deg", "deg", OPT, 0.0, ANY, wind_from_deg,
        "direction the wind blows FROM, earth axes: 0 = from +x (ahead along the runway: a headwind for a landing "
        "along +x), 90 = from +y (the right)"),
};
static const lgSchema lg_wind_schema = SCHEMA(lg_wind_keys, LG_CHECK_NONE);

static const lgKey lg_environment_keys[] = {
    NUM("gravity_mps2", "m/s^2", OPT, 9.80665, GT(0), gravity_mps2, "gravitational acceleration"),
    NUM("air_density_kgpm3", "kg/m^3", OPT, 1.225, GT(0), air_density_kgpm3, "air density (aerodynamic forces)"),
    GROUP_SAME("surface", REQ, lg_surface_schema, NULL, "the landing surface"),
    GROUP_SAME("lift", OPT, lg_lift_schema, "lift = weight (the keys' defaults)", "wing lift"),
    GROUP_SAME("gust", OPT, lg_gust_schema, "no gust", "a roll-gust moment pulse"),
    NUM("side_force_n", "N", OPT, 0.0, ANY, side_force_n,
        "steady force along body y at the CG (+ right), besides the aerodynamic forces"),
    GROUP_SAME("wind", OPT, lg_wind_schema, "calm", "a steady wind in earth axes; the aerodynamic forces act on "
               "the airframe's velocity relative to the air"),
};
#undef T
static const lgSchema lg_environment_schema = SCHEMA(lg_environment_keys, LG_CHECK_NONE);

#define T lgSinusoidDef
#define PERIOD_DOC "period; 0 = a constant offset equal to amplitude (phase_deg is then ignored)"
static const lgKey lg_sinusoid_m_keys[] = {
    NUM("amplitude", "m", REQ, 0, CLOSED(-50, 50), amplitude, "amplitude a of a sin(2 pi t / period_s + phase)"),
    NUM_RULE("period_s", "s", REQ, 0, CLOSED(0, 1e5), period_s, "0, or >= 0.1", PERIOD_DOC),
    NUM("phase_deg", "deg", OPT, 0.0, ANY, phase_deg, "phase at t = 0"),
};
static const lgKey lg_sinusoid_deg_keys[] = {
    NUM("amplitude", "deg", REQ, 0, CLOSED(-45, 45), amplitude, "amplitude a of a sin(2 pi t / period_s + phase)"),
    NUM_RULE("period_s", "s", REQ, 0, CLOSED(0, 1e5), period_s, "0, or >= 0.1", PERIOD_DOC),
    NUM("phase_deg", "deg", OPT, 0.0, ANY, phase_deg, "phase at t = 0"),
};
#undef PERIOD_DOC
#undef T
static const lgSchema lg_sinusoid_m_schema =
    LIST_SCHEMA(lg_sinusoid_m_keys, LG_CHECK_SINUSOID, lgSinusoidDef, LG_MAX_SINUSOIDS);
static const lgSchema lg_sinusoid_deg_schema =
    LIST_SCHEMA(lg_sinusoid_deg_keys, LG_CHECK_SINUSOID, lgSinusoidDef, LG_MAX_SINUSOIDS);

#define T lgDeckDef
static const lgKey lg_deck_keys[] = {
    VEC("pivot_m", "m", OPT, pivot_m, "the ship's centre of motion, deck axes: the rotations turn about it"),
    LIST("surge", lg_sinusoid_m_schema, sinusoids[lg_deck_surge], sinusoid_count[lg_deck_surge],
         "surge (along earth x): a sum of sinusoids"),
    LIST("sway", lg_sinusoid_m_schema, sinusoids[lg_deck_sway], sinusoid_count[lg_deck_sway],
         "sway (along earth y): a sum of sinusoids"),
    LIST("heave", lg_sinusoid_m_schema, sinusoids[lg_deck_heave], sinusoid_count[lg_deck_heave],
         "heave, + up: a sum of sinusoids"),
    LIST("roll", lg_sinusoid_deg_schema, sinusoids[lg_deck_roll], sinusoid_count[lg_deck_roll],
         "roll, + starboard side down: a sum of sinusoids"),
    LIST("pitch", lg_sinusoid_deg_schema, sinusoids[lg_deck_pitch], sinusoid_count[lg_deck_pitch],
         "pitch, + bow up: a sum of sinusoids"),
    LIST("yaw", lg_sinusoid_deg_schema, sinusoids[lg_deck_yaw], sinusoid_count[lg_deck_yaw],
         "yaw, + bow to starboard: a sum of sinusoids"),
    {.name = "history_file", .kind = K_STR, .flags = OPT | NOSTORE, .unit = "-", /* resolved by lg_check_deck */
     .doc = "deck motion from a CSV file with columns t_s,heave_m,pitch_deg,roll_deg[,yaw_deg,surge_m,sway_m], "
            "linear between samples, held outside; path relative to the scenario file's folder",
     .rule = "a readable file; not together with surge ... yaw", .def_text = "none"},
};
#undef T
static const lgSchema lg_deck_schema = SCHEMA(lg_deck_keys, LG_CHECK_DECK);

#define T lgObstacleDef
static const lgPairs lg_profile_pairs = {offsetof(T, profile_count), offsetof(T, profile_x_m), offsetof(T, profile_h_m),
                                         2, LG_MAX_PROFILE_POINTS, "x_m", "h_m", GE(0)};
#define SOLID (BIT(lg_obstacle_box) | BIT(lg_obstacle_bump) | BIT(lg_obstacle_ramp))
static const lgKey lg_obstacle_keys[] = {
    STR_OPT("name", name, "obstacle<i> (i as in obstacles[i], from 0)", "name in scene.json and in messages"),
    ENUM("shape", lg_obstacle_shapes, shape,
         "box (a step), bump (circular segment across the runway), ramp (a wedge rising over length_m, then a step "
         "down) or profile (convex height profile)"),
    NUM("x_m", "m", REQ, 0, ANY, x_m,
        "position along the runway (deck x): centre of a box or bump, start of a ramp, origin of a profile's x"),
    NUM("y_m", "m", OPT, 0.0, ANY, y_m, "position across the runway (deck y): the centre of the width"),
    NUM_WHEN_MASK("length_m", "m", GT(0), length_m, "shape", SOLID, "extent along x (a bump's chord)"),
    NUM("width_m", "m", REQ, 0, GT(0), width_m, "extent across the runway (y), centred on y_m"),
    NUM_WHEN_MASK("height_m", "m", GT(0), height_m, "shape", SOLID, "height above the surface (a bump's crest)"),
    PAIRS_WHEN_MASK_RULE("profile", "m, m", lg_profile_pairs, "shape", BIT(lg_obstacle_profile),
                         "convex (slopes non-increasing); some h_m > 0",
                         "( [x_m, h_m], ... ) points: x relative to x_m, h the height above the surface, closed "
                         "by the surface underneath"),
};
#undef SOLID
#undef T
static const lgSchema lg_obstacle_schema = LIST_SCHEMA(lg_obstacle_keys, LG_CHECK_OBSTACLE, lgObstacleDef,
                                                       LG_MAX_OBSTACLES);

#define T lgPatchDef
static const lgKey lg_patch_keys[] = {
    NUM("start_x_m", "m", REQ, 0, ANY, start_x_m, "patch start along deck x"),
    NUM_RULE("end_x_m", "m", REQ, 0, ANY, end_x_m, "> start_x_m", "patch end along deck x"),
    NUM("friction", "-", REQ, 0, GE(0), friction, "peak tyre-surface friction coefficient on the patch"),
};
#undef T
static const lgSchema lg_patch_schema = LIST_SCHEMA(lg_patch_keys, LG_CHECK_PATCH, lgPatchDef, LG_MAX_PATCHES);

#define T lgBrakingDef
static const lgPairs lg_pedal_pairs = {offsetof(T, pedal.count), offsetof(T, pedal.t_s), offsetof(T, pedal.value), 1,
                                       LG_MAX_SCHEDULE_POINTS, "t_s", "value", CLOSED(0, 1)};
static const lgKey lg_braking_keys[] = {
    PAIRS("pedal", "s, -", REQ, lg_pedal_pairs,
          "( [t_s, value], ... ) brake pedal (0 released .. 1 full) against time, linear in between, held outside"),
    BOOL("anti_skid", 0, anti_skid, "anti-skid on"),
    NUM("target_slip", "-", OPT, 0.12, OPEN(0, 1), target_slip, "slip ratio the anti-skid holds"),
    NUM("gain_per_slip", "1/s", OPT, 20.0, GT(0), gain_per_slip,
        "anti-skid integral gain: pressure fraction removed per unit slip error per second"),
    NUM_RULE("release_slip", "-", OPT, 0.35, OPEN(0, 1), release_slip, "> target_slip",
             "above this slip ratio the anti-skid dumps the pressure at once (skid detected)"),
};
#undef T
static const lgSchema lg_braking_schema = SCHEMA(lg_braking_keys, LG_CHECK_BRAKING);

#define T lgSteeringCommandDef
static const lgPairs lg_steer_pairs = {offsetof(T, angle_deg.count), offsetof(T, angle_deg.t_s),
                                       offsetof(T, angle_deg.value), 1, LG_MAX_SCHEDULE_POINTS, "t_s", "angle_deg",
                                       CLOSED(-180, 180)};
static const lgKey lg_steer_command_keys[] = {
    PAIRS("angle_deg", "s, deg", REQ, lg_steer_pairs,
          "( [t_s, angle_deg], ... ) steering angle against time, + nose wheel to the right; linear in between, held "
          "outside"),
};
#undef T
static const lgSchema lg_steer_command_schema = SCHEMA(lg_steer_command_keys, LG_CHECK_NONE);

#define T lgArrestingDef
static const lgKey lg_arresting_keys[] = {
    NUM("pendant_x_m", "m", REQ, 0, ANY, pendant_x_m, "pendant (cross-deck cable) position along deck x"),
    NUM("pendant_height_m", "m", OPT, 0.05, GE(0), pendant_height_m, "pendant height above the deck"),
    NUM("plateau_n", "N", REQ, 0, GT(0), plateau_n, "arresting engine force plateau"),
    NUM("rise_m", "m", OPT, 10.0, GT(0), rise_m, "runout over which the force rises linearly to the plateau"),
    NUM("damping_nspm", "N s/m", OPT, 0.0, GE(0), damping_nspm, "engine damping on the runout speed"),
    NUM("max_runout_m", "m", REQ, 0, GT(0), max_runout_m, "runout available"),
};
#undef T
static const lgSchema lg_arresting_schema = SCHEMA(lg_arresting_keys, LG_CHECK_ARRESTING);

#define T lgGearCommandDef
static const lgKey lg_gear_command_keys[] = {
    NUM("t_s", "s", REQ, 0, GE(0), t_s, "when the command is given (taken at the first step at or after it)"),
    STR_OPT("gear", gear, "every gear the command applies to",
            "the gear commanded; extend, retract and hold apply to gears with actuator.law = hydraulic, unlock to "
            "gears with a side_stay.lock"),
    ENUM("command", lg_gear_command_names, command,
         "extend (the jack's valve to the side that deploys the gear; the lock's unlock command released), retract "
         "(unlock the down-lock and the valve to the side that stows the gear), hold (valve closed: a trapped "
         "column) or unlock (the lock's unlock actuator only)"),
};
#undef T
static const lgSchema lg_gear_command_schema =
    LIST_SCHEMA(lg_gear_command_keys, LG_CHECK_NONE, lgGearCommandDef, LG_MAX_GEAR_COMMANDS);

#define T lgCommandDef
static const char *const lg_command_steering_names[] = {"steered", "castoring", NULL};
static const char *const lg_hook_names[] = {"up", "down", NULL};
static const char *const lg_wire_names[] = {"slack", "armed", NULL};
/* every command key is optional: absent, the entry leaves that channel as it is */
#define CMD_NUM(n, u, r, f, doc_)                                                                              \
    {.name = n, .kind = K_NUM, .flags = OPT, .unit = u, .range = r, .offset = offsetof(T, f),                  \
     .def_text = "not commanded", .doc = doc_}
#define CMD_ENUM(n, names_, f, doc_)                                                                          \
    {.name = n, .kind = K_ENUM, .flags = OPT, .unit = "-", .names = names_, .offset = offsetof(T, f),         \
     .def_text = "not commanded", .doc = doc_}
static const lgKey lg_command_keys[] = {
    NUM("t_s", "s", REQ, 0, GE(0), t_s,
        "when the command is given; it acts from the next step (t_s + dt_s), as a host's lg_sim_command made "
        "when the simulation reaches t_s"),
    STR_OPT("gear", gear, "every gear that can take the entry's gear-level commands",
            "the gear that steer_angle_deg, tiller, steering, gear_command, actuator_force_n and supply_pressure_pa "
            "act on"),
    CMD_NUM("brake_left", "-", CLOSED(0, 1), brake_left,
            "left brake pedal, 0 released .. 1 full: the brakes of the gears left of the centreline (hinge y < 0; "
            "a centreline gear takes the mean of both pedals); held until the next command, braking.pedal no "
            "longer applies to it"),
    CMD_NUM("brake_right", "-", CLOSED(0, 1), brake_right,
            "right brake pedal, 0 .. 1: the brakes of the gears right of the centreline (hinge y > 0)"),
    {.name = "parking_brake", .kind = K_BOOL, .flags = OPT, .unit = "-", .offset = offsetof(T, parking_brake),
     .def_text = "not commanded",
     .doc = "true: every brake to its max_pressure_pa (through its lag), anti-skid bypassed, whatever the pedals; "
            "false: the pedals again"},
    CMD_NUM("steer_angle_deg", "deg", CLOSED(-180, 180), steer_angle_deg,
            "nose-wheel steering angle command, + wheel to the right, within the gear's steering.max_angle_deg; "
            "the swivel slews to it at no more than steering.rate_dps; steering.angle_deg no longer applies"),
    CMD_NUM("tiller", "-", CLOSED(-1, 1), tiller,
            "tiller, -1 .. 1: the steering angle command as a fraction of the gear's steering.max_angle_deg"),
    CMD_ENUM("steering", lg_command_steering_names, steering,
             "steering mode of a gear with a swivel: steered (the actuator follows the steering command) or "
             "castoring (free, on its shimmy damper)"),
    CMD_ENUM("gear_command", lg_gear_command_names, gear_command,
             "extend, retract, hold or unlock, as gear_commands' command; gear_commands no longer apply to the gear"),
    CMD_NUM("actuator_force_n", "N", GE(0), actuator_force_n,
            "the force of a constant-law actuator (actuator.force_n), > 0 pushing its ends apart"),
    CMD_NUM("supply_pressure_pa", "Pa", GE(0), supply_pressure_pa,
            "the hydraulic jack's supply pressure (gauge), return_pressure_pa .. below relief_pressure_pa; "
            "return_pressure_pa: the system lost"),
    CMD_ENUM("hook", lg_hook_names, hook,
             "tailhook: down (can engage the pendant) or up (cannot engage; an engaged hook stays on the wire while "
             "it is under tension and comes off once the wire's force is 0: slack, or the aircraft at rest)"),
    CMD_ENUM("arresting_wire", lg_wire_names, arresting_wire,
             "the arresting gear: armed (the engine resists pay-out) or slack (the engine pays out freely, no force)"),
};
#undef CMD_NUM
#undef CMD_ENUM
#undef T
static const lgSchema lg_command_schema =
    LIST_SCHEMA(lg_command_keys, LG_CHECK_COMMAND, lgCommandDef, LG_MAX_COMMANDS);

#define T lgDropTestDef
static const lgKey lg_drop_test_keys[] = {
    STR_RULE("gear", gear, "a gear of the model", "the gear that is dropped; the model's other gears are removed"),
    NUM("carriage_mass_kg", "kg", REQ, 0, GT(0), carriage_mass_kg, "carriage mass: the carriage takes the airframe's place (with its radii of gyration) and moves only vertically"),
};
#undef T
static const lgSchema lg_drop_test_schema = SCHEMA(lg_drop_test_keys, LG_CHECK_DROP_TEST);

#define T lgRollingRoadDef
static const lgKey lg_rolling_road_keys[] = {
    NUM("from_s", "s", REQ, 0, GE(0), from_s,
        "from this time the airframe is held at its pose (its velocity then taken out of every body) and the "
        "surface runs backward along its heading at its ground speed then"),
};
#undef T
static const lgSchema lg_rolling_road_schema = SCHEMA(lg_rolling_road_keys, LG_CHECK_ROLLING_ROAD);

#define T lgStaticReactionDef
static const lgKey lg_static_reaction_keys[] = {
    STR_RULE("gear", gear, "a gear of the model; each gear at most once", "the gear whose tyre takes the reaction"),
    NUM("vertical_n", "N", REQ, 0, GE(0), vertical_n, "vertical ground reaction, up on the tyre (body -z)"),
    NUM("drag_n", "N", OPT, 0.0, ANY, drag_n,
        "drag ground reaction, + aft on the tyre (body -x); < 0: forward (reversed braking)"),
    NUM("side_n", "N", OPT, 0.0, ANY, side_n, "side ground reaction on the tyre, + right (body +y)"),
    NUM("pivot_friction", "-", OPT, 0.0, CLOSED(-2, 2), pivot_friction,
        "not 0: the tyre's contact patch twists at this friction coefficient (25.503 pivoting: 0.8), a moment on the "
        "tyre about body z of 2/3 x abs(friction) x vertical_n x a (a uniform circular patch of radius a, the half chord "
        "of the tyre's circle at its static deflection); + about +z (nose right), - the other way"),
    VEC("tow_n", "N", OPT, tow_n,
        "a towing load on the gear at its wheel's axle (the tow fitting, 14 CFR 25.509), body axes: + forward, + right, "
        "+ down; [0, 0, 0] = none"),
    NUM("twist_nm", "N m", OPT, 0.0, CLOSED(-1e8, 1e8), twist_nm,
        "a prescribed twisting moment on the tyre about body z, at its contact patch (14 CFR 25.499(e): the full "
        "steering torque reacted by the ground); + about +z (nose right); 0 = none; not with pivot_friction"),
    NUM("swivel_deg", "deg", OPT, 0.0, CLOSED(-180, 180), swivel_deg,
        "the gear's fork and wheel turned by this angle about the swivel axis and held there for the case (14 CFR "
        "25.509: the auxiliary gear swivelled), + wheel to the right; only on a gear with a swivel (steering.mode "
        "steered or castoring), within its steering.max_angle_deg; 0 = as built"),
    NUM("stroke_m", "m", OPT, -1.0, CLOSED(-1, 100), stroke_m,
        "-1: the oleo's law sets its stroke; >= 0 (within the oleo's stroke_m): the oleo held at this stroke for the "
        "case (14 CFR 25.479(d): the deflection of the dynamic maximum reaction), its force then what equilibrium "
        "needs (the law's at that stroke plus the holding constraint's, in oleo_force_n)"),
    NUM("tyre_deflection_m", "m", OPT, 0.0, CLOSED(0, 10), tyre_deflection_m,
        "> 0: the tyre deflection that places the reaction (the loaded radius R - this) in place of the tyre law's "
        "static deflection under vertical_n (25.479(d)); 0 = that static deflection"),
    BOOL("at_axle", 0, at_axle,
         "true: the reaction acts at the wheel's axle centre line instead of its contact patch (14 CFR 25.479(d)(3))"),
};
#undef T
static const lgSchema lg_static_reaction_schema =
    LIST_SCHEMA(lg_static_reaction_keys, LG_CHECK_NONE, lgStaticReactionDef, LG_MAX_GEARS);

#define T lgStaticLoadsDef
static const lgKey lg_static_loads_keys[] = {
    VEC("load_factor_g", "g", REQ, load_factor_g,
        "the load factor on every body, body axes (x forward, y right, z down; [0, 0, 1] is 1 g down): gravity less "
        "the airframe's acceleration, the inertia relief that balances the ground reactions"),
    NUM("unsprung_load_factor_g", "g", OPT, 0.0, CLOSED(0, 100), unsprung_load_factor_g,
        "> 0: the unsprung bodies (extension, swivel, wheel) take this load factor along the strut's extension "
        "direction instead (25.487 rebound: 20); 0 = load_factor_g"),
    NUM("ramp_s", "s", OPT, 0.3, GT(0), ramp_s,
        "the reactions and load factors rise smoothly (1 - cos) over ramp_s, then hold; the run's values at its end "
        "are the static solution"),
    {.name = "reactions", .kind = K_LIST, .flags = REQ, .unit = "-", .sub = &lg_static_reaction_schema,
     .offset = offsetof(T, reactions), .count_offset = offsetof(T, reaction_count),
     .doc = "the prescribed ground reactions, one group per loaded gear; a gear not listed has none"},
};
#undef T
static const lgSchema lg_static_loads_schema = SCHEMA(lg_static_loads_keys, LG_CHECK_STATIC_LOADS);

#define T lgScenarioDef
static const lgKey lg_solver_keys[] = {
    NUM("cfm", "-", OPT, 1e-9, CLOSED(0, 1e-3), solver_cfm,
        "ODE's global constraint-force mixing: the joints' softness; the gear's loads must not depend on it "
        "(a test varies it tenfold either way)"),
    NUM("erp", "-", OPT, 0.2, OPEN_CLOSED(0, 1), solver_erp, "ODE's global error-reduction parameter (drift correction per step)"),
    BOOL("wheel_gyroscopic_implicit", 1, solver_wheel_gyro_implicit,
         "true: ODE's implicit gyroscopic step for the wheels (stable, but it damps a spinning wheel's yawing by an "
         "amount that grows with spin and step: docs/physics.md); false: lgsim's own explicit gyroscopic torque (the "
         "wheel_gyroscopic element: no numerical damping), as shimmy studies need"),
};
static const lgSchema lg_solver_schema = SCHEMA(lg_solver_keys, LG_CHECK_NONE);

static const lgKey lg_scenario_keys[] = {
    STR_RULE("name", name, "letters, digits, '_', '-' and '.' only",
             "scenario name; it names the default output folder out/<name>/"),
    {.name = "model", .kind = K_STR, .flags = REQ | NOSTORE, .unit = "-", .rule = "a readable model file",
     .doc = "the model file, relative to the scenario file's folder"},
    NUM("duration_s", "s", REQ, 0, GT(0), duration_s, "simulated time"),
    NUM_RULE("dt_s", "s", REQ, 0, GT(0), dt_s, "< duration_s", "integration step"),
    INT("max_steps", OPT, 100000000, CLOSED(1, 2000000000), max_steps,
        "the most integration steps (duration_s / dt_s) a run may take: a guard against a mistyped step or "
        "duration; raise it with --set max_steps=N"),
    {.name = "output_interval_s", .kind = K_NUM, .flags = OPT, .unit = "s", .range = GT(0),
     .offset = offsetof(T, output_interval_s), .rule = ">= dt_s", .def_text = "dt_s (one sample per step)",
     .doc = "sample spacing of timeseries.csv"},
    BOOL("stop_on_collapse", 1, stop_on_collapse,
         "true: a belly strike ends the run (end_reason belly_strike); false: it is recorded and the run goes on "
         "without an airframe contact force"),
    BOOL("stop_when_stopped", 0, stop_when_stopped,
         "end the run (end_reason stopped) once the airframe is at rest on its gear"),
    GROUP_SAME("solver", OPT, lg_solver_schema, "the keys' defaults", "ODE solver settings"),
    GROUP("initial", REQ, lg_initial_schema, initial, NULL, "initial state of the airframe"),
    GROUP("environment", REQ, lg_environment_schema, environment, NULL, "gravity, air, wind, surface, lift, gust"),
    GROUP("drop_test", OPT, lg_drop_test_schema, drop_test, "no drop test",
          "drop-test rig: one gear on a carriage constrained to vertical motion"),
    GROUP("rolling_road", OPT, lg_rolling_road_schema, rolling_road, "the airframe free",
          "a rolling-road rig: the airframe held from from_s, the surface running under the wheels along its heading "
          "at its ground speed then (a shimmy test rig); not with drop_test, static_loads or deck motion"),
    GROUP("static_loads", OPT, lg_static_loads_schema, static_loads, "a dynamic run",
          "a quasi-static load case: the airframe held fixed, prescribed ground reactions at the tyres' contact "
          "points (the tyres do not touch the surface), the gear settles to the static solution; not with drop_test"),
    GROUP("deck", OPT, lg_deck_schema, deck, "a surface at rest",
          "landing-surface (ship deck) motion about a pivot: sinusoids or a history file"),
    LIST("obstacles", lg_obstacle_schema, obstacles, obstacle_count,
         "convex obstacles on the surface, deck axes (x along the runway)"),
    LIST("patches", lg_patch_schema, patches, patch_count, "stretches of runway with their own friction"),
    GROUP("braking", OPT, lg_braking_schema, braking, "no braking",
          "brake pedal and anti-skid, acting on every gear that has a brake"),
    GROUP("steering", OPT, lg_steer_command_schema, steering, "no command (steered gears stay at 0)",
          "nose-wheel steering command for the gears with steering.mode = steered"),
    GROUP("arresting_gear", OPT, lg_arresting_schema, arresting, "none",
          "a cross-deck pendant and arresting engine; the model needs a hook"),
    {.name = "gear_commands", .kind = K_LIST, .flags = OPT, .unit = "-", .sub = &lg_gear_command_schema,
     .offset = offsetof(T, gear_commands), .count_offset = offsetof(T, gear_command_count),
     .rule = "t_s non-decreasing; gears of the model that can take the command",
     .def_text = "no commands: hydraulic jacks stay selected to deploy (supply to the side that holds the gear down), "
                 "locks stay locked unless a load breaks them",
     .doc = "the gear command schedule: ( { t_s; gear; command; }, ... ) in time order"},
    {.name = "commands", .kind = K_LIST, .flags = OPT, .unit = "-", .sub = &lg_command_schema,
     .offset = offsetof(T, commands), .count_offset = offsetof(T, command_count),
     .rule = "t_s non-decreasing; each entry sets a command; gears of the model that can take them",
     .def_text = "no commands: the brakes follow braking.pedal, steering follows steering.angle_deg, the gears "
                 "gear_commands",
     .doc = "runtime commands in time order: ( { t_s; gear; brake_left; ... }, ... ), each what a host's "
            "lg_sim_command gives (docs/embedding.md); a channel once commanded keeps its value until the next "
            "command, and its schedule (braking.pedal, steering.angle_deg, gear_commands) no longer applies"},
    {.name = "model_override", .kind = K_OVERRIDE, .flags = OPT, .unit = "-", .def_text = "none",
     .rule = "existing gears only",
     .doc = "a tree like the model file, merged over it before validation: groups merge key by key, any other "
            "value (a list too) replaces the model's"},
};
#undef T
const lgSchema lg_scenario_schema = SCHEMA(lg_scenario_keys, LG_CHECK_SCENARIO);
