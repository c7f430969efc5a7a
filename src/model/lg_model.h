/* lg_model.h - definition structs for everything a model and a scenario build.
 *
 * Each struct is plain data with units in every field name. The config loader
 * (lg_config.c) fills them from libconfig files; the ODE builder (src/sim/)
 * turns them into bodies, joints and force elements. The lg_default_*
 * initialisers fill in the key tables' defaults (lg_keys.c, the only place
 * a default is written) so a test can build a model without any file.
 *
 * Axes: model geometry in aircraft body axes, origin at the airframe centre
 * of gravity: x forward, y right, z down. Angles in files are degrees. */
#ifndef LG_MODEL_H
#define LG_MODEL_H

#include <stdbool.h>

#include "base/lg_base.h"

#define LG_MAX_CONTACT_POINTS 16
#define LG_MAX_SCHEDULE_POINTS 32
#define LG_MAX_SINUSOIDS 4
#define LG_MAX_OBSTACLES 16
#define LG_MAX_PATCHES 16
#define LG_MAX_PROFILE_POINTS 16

typedef enum lgOleoLaw { lg_oleo_linear = 0, lg_oleo_polytropic = 1 } lgOleoLaw;

/* Oleo-pneumatic shock absorber. Stroke s is compression from fully
 * extended (s = 0, top-out) to fully closed (s = stroke_m, bottom-out). */
typedef struct lgOleoDef {
    lgOleoLaw law;
    double stroke_m;                 /* usable stroke, bottom-out stop here */
    /* linear law (HL-20 paper): F = K s + C s' */
    double stiffness_npm;            /* K */
    double damping_nspm;             /* C */
    /* polytropic law (seed 002): F = F0 (1 - s/sm)^(-n ck) + sign(s') d s'^2 */
    double preload_n;                /* F0, gas force at full extension */
    double gas_length_m;             /* sm, stroke at which gas volume would vanish (> stroke_m) */
    double polytropic_index;         /* n, 1.0 (isothermal) .. 1.4 (adiabatic) */
    double ck;                       /* real-gas correction, 0.9 .. 1.1 */
    double damping_compression_nspm2; /* d for s' > 0 */
    double damping_rebound_nspm2;    /* d for s' < 0, usually larger */
    /* both laws */
    double seal_friction_n;          /* Coulomb seal friction magnitude, 0 = none */
    double friction_velocity_mps;    /* rate over which seal friction is smoothed (tanh) */
    double stop_stiffness_npm;       /* top-out/bottom-out stop spring */
    double stop_damping_nspm;        /* stop damper (acts only while in a stop) */
} lgOleoDef;

typedef enum lgTyreVertical { lg_tyre_linear = 0, lg_tyre_pressure = 1 } lgTyreVertical;

/* Tyre: vertical spring-damper on radial deflection, slip-ratio longitudinal
 * force through a Magic-Formula-shaped curve, slip-angle lateral force,
 * combined-slip friction circle, rolling resistance. */
typedef struct lgTyreDef {
    lgTyreVertical vertical;
    double radius_m;                 /* unloaded outer radius */
    double width_m;                  /* section width */
    double stiffness_npm;            /* linear law */
    double pressure_pa;              /* inflation (gauge) pressure, pressure law */
    double damping_nspm;             /* radial damping */
    double curve_b;                  /* Magic-Formula stiffness factor B */
    double curve_c;                  /* shape factor C */
    double curve_e;                  /* curvature factor E */
    double cornering_per_rad;        /* lateral force slope per unit normal load, 1/rad */
    double rolling_resistance;       /* rolling-resistance coefficient (force / normal load) */
    double low_speed_mps;            /* below this ground speed slip uses this speed in the denominator */
    /* lateral relaxation length from the tyre's size (lg_tyre_limits.h):
     * L = k_d d (1 - c_delta delta / d), d = 2 radius_m */
    double relaxation_per_diameter;
    double relaxation_deflection_factor;
    /* bottoming: beyond this deflection the rim bears through the tyre */
    double bottoming_deflection_m;   /* 0 = 0.6 x width_m */
    double rim_stiffness_npm, rim_damping_nspm;
    double longitudinal_relaxation_m;/* rolling distance for the longitudinal slip to build up (transient slip) */
    /* aligning moment t F_y: the trail t, or t = ratio x the contact half-length (issue 12) */
    double pneumatic_trail_m;
    double pneumatic_trail_per_half_length;
} lgTyreDef;

typedef struct lgWheelDef {
    double mass_kg;
    double spin_inertia_kgm2;        /* about the axle */
} lgWheelDef;

/* Brake: torque M = p A mu_pad R_mean n_faces (seed 002's M = Fb f Rd),
 * applied on the axle hinge as a friction torque that can hold the wheel. */
typedef struct lgBrakeDef {
    bool present;
    double piston_area_m2;           /* total piston area per friction face */
    double pad_friction;             /* pad-disc friction coefficient */
    double mean_radius_m;            /* mean friction radius of the disc */
    int friction_faces;              /* number of rubbing faces */
    double max_pressure_pa;          /* pressure at full pedal */
    double lag_s;                    /* first-order hydraulic lag of the pressure */
} lgBrakeDef;

typedef enum lgSteeringMode { lg_steer_fixed = 0, lg_steer_steered = 1, lg_steer_castoring = 2 } lgSteeringMode;

/* Swivel about the strut axis between the sprung extension and a fork that
 * carries the axle (nose-wheel steering or castoring). */
typedef struct lgSteeringDef {
    lgSteeringMode mode;
    double max_angle_deg;            /* steering angle limit either side */
    double rate_dps;                 /* actuator rate limit */
    double torque_nm;                /* actuator torque limit */
    double damping_nmsprad;          /* castoring shimmy damper */
    double trail_m;                  /* axle behind the swivel axis (mechanical trail) */
    double fork_mass_kg;
    double fork_inertia_kgm2;        /* about the swivel axis */
    /* swivel compliance and shimmy (laws/lg_swivel.h): the torque link's
     * torsion about the swivel axis with its free play, and the damper law */
    double torsion_stiffness_nmprad; /* 0 = none: steered rigidly by its motor, or castoring freely */
    double torsion_damping_nmsprad;  /* the link's damping while engaged */
    double free_play_deg;            /* dead band, total width */
    double free_play_smoothing_deg;  /* width of the stiffness ramp at the band's edges */
    int damper_law;                  /* lgSwivelDamperLaw: 0 linear (damping_nmsprad), 1 orifice */
    double damper_orifice_nms2prad2; /* orifice damper M = -c theta' |theta'| */
} lgSteeringDef;

/* Double-acting hydraulic jack (the law: laws/lg_actuator.h). Its extension
 * x runs from 0 (fully retracted) to stroke_m; the head chamber is on the
 * piston side, the annulus on the rod side. Pressures are gauge. */
typedef struct lgJackDef {
    double piston_area_m2;       /* A_h, head side (bore area) */
    double rod_area_m2;          /* A_r; annulus A_a = A_h - A_r */
    double stroke_m;             /* x from 0 (retracted) to stroke_m (extended) */
    double head_dead_volume_m3;  /* V_h0: head chamber at x = 0, with its line to the valve */
    double annulus_dead_volume_m3; /* V_a0: annulus chamber at x = stroke, with its line */
    double supply_pressure_pa;   /* p_s (gauge) */
    double return_pressure_pa;   /* p_r (gauge) */
    double relief_pressure_pa;   /* chamber pressure cap (gauge) */
    double bulk_modulus_pa;      /* beta, effective (fluid, hose and air) */
    double fluid_density_kgpm3;  /* rho */
    double discharge_coefficient;/* Cd of the sharp-edged orifices */
    double port_area_m2;         /* A0, valve port (restrictor) area per path */
    double cushion_length_m;     /* travel over which a cushion closes; 0 = no cushion */
    double cushion_area_m2;      /* flow area left at the very end of stroke */
} lgJackDef;

/* Side-stay down-lock (the law: laws/lg_lock.h): a lock link held over
 * centre by a spring; the load along the link that tries to push it back
 * through centre breaks it beyond capacity_n. */
typedef struct lgLockDef {
    double capacity_n;              /* breaking load along the lock link the spring resists */
    double unlock_travel_s;         /* time from breaking to fully unlocked (0 = at once) */
    double unlock_actuator_force_n; /* unlock actuator pull, taken off the capacity while commanded */
    bool relock;                    /* re-engage on returning to the locked position */
} lgLockDef;

typedef enum lgActuatorLaw { lg_actuator_constant = 0, lg_actuator_hydraulic = 1 } lgActuatorLaw;

typedef enum lgGearType { lg_gear_single_bar = 0, lg_gear_four_bar = 1 } lgGearType;
typedef enum lgActuatorAttach { lg_attach_strut = 0, lg_attach_knee = 1 } lgActuatorAttach;

/* A box-section link: mass = density * section * length, inertia of a box
 * with a square section of side sqrt(section). */
typedef struct lgLinkDef {
    double length_m;
    double section_m2;
    double density_kgpm3;
} lgLinkDef;

/* A gear's allowable limit loads (0 = none given): `lgsim loads` states the
 * margin of safety against each. */
typedef struct lgAllowablesDef {
    double vertical_n, drag_n, side_n;     /* at the axle */
    double bearing_n, side_stay_n, actuator_n, lock_n, oleo_n;
    double torque_link_nm;                 /* torsion about the strut axis */
} lgAllowablesDef;

typedef struct lgGearDef {
    char name[LG_NAME_MAX];
    char source_file[LG_PATH_MAX];   /* where the gear group was read, for messages */
    int source_line;
    lgGearType type;
    /* strut: hinged at hinge_m, hangs straight down (+z body) when deployed */
    double hinge_m[3];
    double fold_direction[3];        /* direction the strut's lower end moves when folding (unit, body axes) */
    lgLinkDef strut;
    double extension_length_m;       /* axle below the strut's lower end at s = 0 */
    double extension_mass_kg;        /* sprung-extension (piston + axle) mass */
    /* four-bar side stay: two links from the strut to a second airframe hinge */
    double stay_strut_attach_m;      /* distance along the strut from its hinge */
    double stay_airframe_hinge_m[3];
    lgLinkDef stay_upper;            /* from the airframe hinge to the knee */
    lgLinkDef stay_lower;            /* from the knee to the strut */
    bool knee_toward_strut_hinge;    /* which of the two knee solutions */
    /* the stay's down-lock at the knee (four-bar gears); lock_present false = none */
    bool lock_present;
    lgLockDef lock;
    double lock_arm_m;               /* lock link's lever arm about the knee axis */
    /* actuator */
    lgActuatorLaw actuator_law;
    lgActuatorAttach actuator_attach;
    double actuator_airframe_point_m[3];
    double actuator_strut_attach_m;  /* for attach = strut: distance along strut */
    double actuator_force_n;         /* constant law: magnitude, > 0 pushes the ends apart */
    lgJackDef jack;                  /* hydraulic law */
    double actuator_retracted_length_m; /* hydraulic: distance between the ends at x = 0; 0 = from the deployed geometry */
    /* the up-stop at the strut hinge (the stowed position); 0 = none */
    double stowed_angle_deg;
    /* the deployed stop: at the knee of a four-bar gear's side stay (the
     * knee cannot straighten past deployed), at the strut hinge of a
     * single-bar gear; a stiff rotational spring-damper applied implicitly */
    double deployed_stop_stiffness_nmprad;
    double deployed_stop_damping_nmsprad;
    /* the strut's bending out of its fold plane, lumped at the strut hinge
     * as a rotational spring-damper; 0 = rigid */
    double strut_bending_stiffness_nmprad;
    double strut_bending_damping_nmsprad;
    lgOleoDef oleo;
    lgWheelDef wheel;
    lgTyreDef tyre;
    lgBrakeDef brake;
    lgSteeringDef steering;
    lgAllowablesDef allowables;
} lgGearDef;

typedef struct lgContactPointDef {
    char name[LG_NAME_MAX];
    double position_m[3];            /* body axes */
} lgContactPointDef;

/* Airframe aerodynamics in wind axes (the law and its equations:
 * src/laws/lg_aero.h). Coefficients are the data's, per radian of alpha and
 * beta and per unit of the non-dimensional rates p b / 2V, q c / 2V,
 * r b / 2V. */
typedef struct lgAeroDef {
    double reference_area_m2;  /* S */
    double span_m;             /* b, lateral reference length */
    double chord_m;            /* c, longitudinal reference length */
    double lift_0;             /* CL at alpha = 0 */
    double lift_alpha_per_rad; /* dCL/dalpha */
    double lift_scale;         /* multiplies CL (1: the data's own), see lg_aero_lift_scale; not a key:
                                * the simulation sets it from environment.lift */
    double drag_0;             /* CD at CL = 0 */
    double drag_lift2;         /* k in CD = CD0 + k CL^2 */
    double side_beta_per_rad;  /* CY_beta */
    double roll_beta_per_rad;  /* Cl_beta */
    double roll_p;             /* Cl_p, per unit p b / 2V */
    double pitch_0;            /* Cm at alpha = 0 */
    double pitch_alpha_per_rad;/* Cm_alpha */
    double pitch_q;            /* Cm_q, per unit q c / 2V */
    double yaw_beta_per_rad;   /* Cn_beta */
    double yaw_r;              /* Cn_r, per unit r b / 2V */
    double moment_reference_m[3]; /* aerodynamic reference point from the CG, body axes */
    double scaled_lift_point_m[3];/* where the lift added by lift_scale acts, from the CG, body axes */
} lgAeroDef;

/* How the airframe is drawn (the renderer's, no effect on the dynamics):
 * a Wavefront OBJ mesh, or a parametric body of a fuselage, a wing and
 * tails from their dimensions; body axes (x forward, y right, z down), m,
 * about the model's reference point. A lifting surface: a trapezoid from
 * its root (at y = 0, or y_m for a fin) out to span_m / 2 (a fin: up
 * height_m), leading edge at root_x_m swept back by sweep_deg. */
typedef struct lgLiftingSurfaceShapeDef {
    bool present;
    double span_m;                   /* tip to tip (a fin: its height) */
    double root_chord_m, tip_chord_m;
    double sweep_deg;                /* leading-edge sweep, + back */
    double root_x_m;                 /* the root's leading edge, body x */
    double y_m;                      /* a fin: its root's distance off the centreline (a pair at +-y_m) */
    double z_m;                      /* the root chord's height, body z (+ down) */
    double dihedral_deg;             /* a wing or tail: + tips up; a fin: cant from the vertical, + tips outboard */
    int count;                       /* a fin: 1 on the centreline, or 2 (a pair at +-y_m) */
} lgLiftingSurfaceShapeDef;

typedef struct lgAirframeShapeDef {
    bool present;                    /* a shape group was given (else: a parametric body from the contact points) */
    char mesh_path[LG_PATH_MAX];     /* resolved OBJ path; "" = parametric */
    bool fuselage_present;
    double fuselage_length_m, fuselage_diameter_m, fuselage_nose_x_m;
    lgLiftingSurfaceShapeDef wing, horizontal_tail, vertical_tail;
} lgAirframeShapeDef;

typedef struct lgAirframeDef {
    int source_line;                 /* the airframe group's line in the model file, for messages */
    lgAirframeShapeDef shape;
    double mass_kg;
    double ixx_kgm2, iyy_kgm2, izz_kgm2, ixz_kgm2;
    double drag_area_m2;             /* Cd * S for the drag force 1/2 rho V^2 CdS (without aero) */
    bool aero_present;               /* an aero group was given */
    lgAeroDef aero;
    int contact_point_count;
    lgContactPointDef contact_points[LG_MAX_CONTACT_POINTS];
} lgAirframeDef;

/* Tailhook: an arm pivoted on the airframe whose point catches the
 * cross-deck pendant. The arm is free to swing, so it trails along the
 * cable: the cable tension reaches the airframe at the pivot, directed at
 * the point where the pendant was caught. */
typedef struct lgHookDef {
    bool present;
    double point_m[3];               /* hook point (extended), body axes */
    double pivot_m[3];               /* arm pivot on the airframe, body axes */
} lgHookDef;

/* The design data the ground-load cases need (14 CFR 25.473, 25.493):
 * weights and landing speeds; used by `lgsim loads`, not by a run. */
typedef struct lgLoadsDataDef {
    bool present;
    int source_line;                 /* the loads group's line, for messages */
    double landing_mass_kg;          /* design landing mass */
    double takeoff_mass_kg;          /* design take-off mass */
    double ramp_mass_kg;             /* design ramp mass (25.493 braked roll at 1.0 g); 0 = takeoff_mass_kg */
    double vl1_mps;                  /* 25.473 V_L1: the lowest touchdown ground speed */
    double vl2_mps;                  /* 25.473 V_L2: 1.25 V_L2 is the highest */
    double tail_down_pitch_deg;      /* 25.481 attitude (the stall angle); 0 = from the airframe's contact points */
} lgLoadsDataDef;

typedef struct lgModelDef {
    char name[LG_NAME_MAX];
    char source_path[LG_PATH_MAX];
    lgAirframeDef airframe;
    lgHookDef hook;
    lgLoadsDataDef loads;
    double collapse_angle_deg;       /* a strut beyond this angle counts as collapsed */
    int gear_count;
    lgGearDef gears[LG_MAX_GEARS];
} lgModelDef;

/* Initial state of the airframe. The airframe is placed so that the lowest
 * tyre bottom is gear_height_m above the surface. */
typedef struct lgInitialDef {
    double gear_height_m;
    double speed_mps;                /* horizontal ground speed along the ground track (yaw_deg - crab_deg) */
    double sink_rate_mps;            /* downward speed, > 0 descending */
    double roll_deg, pitch_deg, yaw_deg;
    double crab_deg;                 /* heading minus ground track, + nose right of the track */
    double roll_rate_dps, pitch_rate_dps, yaw_rate_dps;
    bool wheels_spinning;            /* true: wheels start at rolling speed */
    double swivel_deg;               /* swivel kick: swivelling gears start turned by this (issue 12) */
    double swivel_release_s;         /* the kick held until this time, then released */
} lgInitialDef;

typedef struct lgEnvironmentDef {
    double gravity_mps2;
    double air_density_kgpm3;
    double surface_friction;         /* peak tyre-surface friction coefficient */
    double lift_fraction;            /* lift = fraction * weight at the reference state (FAR 25.473: 1.0) */
    double lift_reference_speed_mps; /* no aero: > 0 lift scales with (V / Vref)^2, capped at 1;
                                      * aero: the reference airspeed (0: the initial ground speed) */
    double lift_reference_alpha_deg; /* angle of attack at which lift = fraction * weight */
    char lift_origin[160];           /* where the lift group's reference state was given ("FILE:LINE", "--set ..."),
                                      * for messages; "" = the keys' defaults */
    double lift_zero_alpha_deg;      /* no aero: zero-lift angle of attack; equal to the reference = no alpha effect */
    bool lift_scaled;                /* aero: scale the data's lift to fraction * weight (false: the data's own) */
    bool lift_constant;              /* lift = fraction * weight throughout (the 25.473 design assumption) */
    double gust_roll_moment_nm;      /* roll-gust moment pulse about body x, + rolls right wing down */
    double gust_start_s;
    double gust_duration_s;
    double side_force_n;             /* steady force along body y at the CG (+ right) */
    /* steady wind in earth axes: the air moves at wind_speed_mps toward
     * wind_from_deg + 180 (from_deg 0: from +x, ahead along the runway) */
    double wind_speed_mps;
    double wind_from_deg;
} lgEnvironmentDef;

/* A time schedule: values at times, linear in between, held outside. */
typedef struct lgScheduleDef {
    int count;
    double t_s[LG_MAX_SCHEDULE_POINTS];
    double value[LG_MAX_SCHEDULE_POINTS];
} lgScheduleDef;

typedef struct lgSinusoidDef {
    double amplitude;                /* m for translations, deg for rotations */
    double period_s;
    double phase_deg;
} lgSinusoidDef;

typedef enum lgDeckAxis { lg_deck_surge, lg_deck_sway, lg_deck_heave, lg_deck_roll, lg_deck_pitch, lg_deck_yaw, lg_deck_axes } lgDeckAxis;

/* The landing surface: a kinematic ODE body. Deck axes: x forward along
 * the runway / flight deck, y right, z down, origin on the surface at the
 * earth origin at rest. Motion about pivot_m (the ship's centre of motion,
 * deck axes): surge, sway, heave (+ up) in m and roll, pitch (+ bow up),
 * yaw in deg, each a sum of sinusoids or a time history from a CSV file. */
typedef struct lgDeckDef {
    double pivot_m[3];
    int sinusoid_count[lg_deck_axes];
    lgSinusoidDef sinusoids[lg_deck_axes][LG_MAX_SINUSOIDS];
    char history_path[LG_PATH_MAX];  /* CSV t_s,heave_m,pitch_deg,roll_deg[,yaw_deg,surge_m,sway_m]; "" = none */
} lgDeckDef;

typedef enum lgObstacleShape { lg_obstacle_box = 0, lg_obstacle_bump = 1, lg_obstacle_ramp = 2, lg_obstacle_profile = 3 } lgObstacleShape;

/* Convex obstacles on the surface (deck axes, x along the runway):
 * box (a step): centre_m (x, y; resting on the surface) and size_m;
 * bump: a cylinder across the runway, chord length_m along x, height_m above the surface, width_m;
 * ramp: a wedge rising from x_m over length_m to height_m, then dropping (a step down);
 * profile: a convex heights profile (x, h) points, extruded over width_m. */
typedef struct lgObstacleDef {
    int source_line;                 /* its group's line in the scenario file, for messages */
    lgObstacleShape shape;
    char name[LG_NAME_MAX];
    double x_m, y_m;                 /* reference position on the surface */
    double length_m, width_m, height_m;
    int profile_count;
    double profile_x_m[LG_MAX_PROFILE_POINTS], profile_h_m[LG_MAX_PROFILE_POINTS];
} lgObstacleDef;

/* A stretch of runway with its own friction (dry, wet, ice). */
typedef struct lgPatchDef {
    double start_x_m, end_x_m;       /* along deck x */
    double friction;
} lgPatchDef;

/* Brakes and anti-skid, acting on every gear that has a brake. */
typedef struct lgBrakingDef {
    lgScheduleDef pedal;             /* 0..1 against time */
    bool anti_skid;
    double target_slip;              /* slip ratio the anti-skid holds */
    double gain_per_slip;            /* pressure fraction removed per unit slip error per second (integral gain) */
    double release_slip;             /* above this slip, dump pressure at once (skid detected) */
} lgBrakingDef;

/* Nose-wheel steering command: angle (deg, + nose wheel to the right) against time. */
typedef struct lgSteeringCommandDef {
    lgScheduleDef angle_deg;
} lgSteeringCommandDef;

/* Arresting gear: the pendant across the deck at pendant_x_m (deck axes)
 * catches the hook; the engine pulls back along the runout with a force
 * rising linearly over rise_m to plateau_n, plus damping. */
typedef struct lgArrestingDef {
    bool present;
    double pendant_x_m;
    double pendant_height_m;         /* pendant above the deck */
    double plateau_n;
    double rise_m;
    double damping_nspm;
    double max_runout_m;
} lgArrestingDef;

/* A gear command at a time (scenario gear_commands): extend or retract the
 * gear (the jack's valve to the side that deploys or stows it; retract also
 * commands the down-lock to unlock), hold (valve closed), unlock (the
 * down-lock's unlock actuator only). */
typedef enum lgGearCommandKind {
    lg_command_extend = 0,
    lg_command_retract = 1,
    lg_command_hold = 2,
    lg_command_unlock = 3,
} lgGearCommandKind;

#define LG_MAX_GEAR_COMMANDS 32

typedef struct lgGearCommandDef {
    double t_s;
    char gear[LG_NAME_MAX];          /* "" = every gear the command applies to */
    lgGearCommandKind command;
} lgGearCommandDef;

/* Runtime command channels: what a host's lg_sim_command (lgsim.h, whose
 * lgCommandKind has these values) and the scenario's `commands` list set. */
typedef enum lgCommandChannel {
    lg_cmd_brake_left = 0,       /* left brake pedal, 0 .. 1: the brakes of the gears at body y < 0 */
    lg_cmd_brake_right,          /* right pedal: gears at y > 0 (a centreline gear takes the mean of both) */
    lg_cmd_parking_brake,        /* 1 set (full pressure, anti-skid bypassed), 0 released */
    lg_cmd_steer_angle_deg,      /* nose-wheel steering angle, deg, + wheel to the right */
    lg_cmd_tiller,               /* -1 .. 1 of the gear's steering.max_angle_deg */
    lg_cmd_steering_mode,        /* lgSteeringMode: steered or castoring */
    lg_cmd_gear,                 /* lgGearCommandKind: extend, retract, hold, unlock */
    lg_cmd_actuator_force_n,     /* constant-law actuator force, N */
    lg_cmd_supply_pressure_pa,   /* hydraulic jack supply pressure (gauge), Pa */
    lg_cmd_hook,                 /* 0 up, 1 down */
    lg_cmd_arresting_wire,       /* 0 slack, 1 armed */
    lg_cmd_channels
} lgCommandChannel;

/* a recorded pilot input: 16 384 entries, 4.5 min of a 60 Hz recording, longer where the
 * recording keeps only the changes of its inputs (about 2.6 MB of the scenario) */
#define LG_MAX_COMMANDS 16384

/* One entry of the scenario's `commands` list: the channels it sets (bit c
 * of given for channel c) at t_s. gear names the gear of the gear-level
 * channels (steering, gear command, actuator force, supply pressure); ""
 * = every gear that can take them. */
typedef struct lgCommandDef {
    double t_s;
    char gear[LG_NAME_MAX];
    unsigned given;
    double brake_left, brake_right;
    bool parking_brake;
    double steer_angle_deg, tiller;
    int steering;                    /* index into {steered, castoring} */
    lgGearCommandKind gear_command;
    double actuator_force_n, supply_pressure_pa;
    int hook;                        /* 0 up, 1 down */
    int arresting_wire;              /* 0 slack, 1 armed */
    int source_line;                 /* the entry's line in the scenario file */
} lgCommandDef;


/* A carriage constrained to vertical motion (drop test rig). */
/* A rolling-road rig (a drum test of the gear on its airframe): from
 * from_s on, the airframe is held at its pose and the surface runs backward
 * under the wheels along the airframe's heading at its ground speed at that
 * time, so the gears roll on with their mounting held (a shimmy test rig). */
typedef struct lgRollingRoadDef {
    bool enabled;
    double from_s;
} lgRollingRoadDef;

typedef struct lgDropTestDef {
    bool enabled;
    char gear[LG_NAME_MAX];          /* the gear that is dropped; the others are removed */
    double carriage_mass_kg;
} lgDropTestDef;

/* A prescribed ground reaction on one gear's tyre (a quasi-static case),
 * body axes: vertical up on the tyre, drag aft, side + right. */
typedef struct lgStaticReactionDef {
    char gear[LG_NAME_MAX];
    double vertical_n, drag_n, side_n;
    double pivot_friction;           /* not 0: the patch twists at |this| friction (25.503), + about body +z */
    double tow_n[3];                 /* a towing load at the wheel's axle (the tow fitting, 25.509), body axes */
    double twist_nm;                 /* a prescribed twisting moment on the tyre about body z (25.499(e)), + nose right */
    double swivel_deg;               /* the gear's swivel held at this angle for the case (25.509), + wheel right */
    double stroke_m;                 /* >= 0: the oleo held at this stroke (25.479(d)); -1: its law sets it */
    double tyre_deflection_m;        /* > 0: the tyre's deflection the reaction point uses; 0: its static one */
    bool at_axle;                    /* the reaction acts at the axle centre line (25.479(d)(3)) */
} lgStaticReactionDef;

/* A quasi-static load case: the airframe held fixed, the ground reactions
 * prescribed at the tyres' contact points, every body loaded by the
 * inertia-relieved gravity load_factor_g g (body axes); the linkage settles
 * to the static solution. */
typedef struct lgStaticLoadsDef {
    bool enabled;
    double load_factor_g[3];           /* g, body axes (z down): gravity less the airframe's acceleration */
    double unsprung_load_factor_g;     /* > 0: the unsprung bodies' load factor along the strut's extension instead (25.487) */
    double ramp_s;                   /* the reactions rise smoothly over ramp_s, then hold */
    int reaction_count;
    lgStaticReactionDef reactions[LG_MAX_GEARS];
} lgStaticLoadsDef;

typedef struct lgScenarioDef {
    char name[LG_NAME_MAX];
    char source_path[LG_PATH_MAX];
    lgModelDef model;
    double duration_s;
    double dt_s;
    int max_steps;             /* the most steps duration_s / dt_s may ask for */
    double output_interval_s;        /* sample spacing of timeseries.csv */
    lgInitialDef initial;
    lgEnvironmentDef environment;
    lgDropTestDef drop_test;
    lgRollingRoadDef rolling_road;
    lgStaticLoadsDef static_loads;
    lgDeckDef deck;
    int obstacle_count;
    lgObstacleDef obstacles[LG_MAX_OBSTACLES];
    int patch_count;
    lgPatchDef patches[LG_MAX_PATCHES];
    lgBrakingDef braking;
    lgSteeringCommandDef steering;
    lgArrestingDef arresting;
    int gear_command_count;
    lgGearCommandDef gear_commands[LG_MAX_GEAR_COMMANDS]; /* in time order */
    int command_count;
    lgCommandDef commands[LG_MAX_COMMANDS];               /* runtime commands from the file, in time order */
    bool stop_when_stopped;          /* end the run (end_reason "stopped") once the airframe is at rest on its gear */
    bool stop_on_collapse;           /* true: a belly strike ends the run; false: recorded, the run goes on */
    double solver_cfm;               /* ODE's global constraint-force mixing */
    double solver_erp;               /* ODE's global error-reduction parameter */
    bool solver_wheel_gyro_implicit; /* ODE's implicit gyroscopic step for the wheels (its default) */
} lgScenarioDef;

/* A deck-motion time history. All seven arrays hold count samples (columns
 * absent from the file are zeros); t_s strictly increasing. */
typedef struct lgDeckHistory {
    int count;
    double *t_s, *heave_m, *pitch_deg, *roll_deg, *yaw_deg, *surge_m, *sway_m;
} lgDeckHistory;

void lg_default_oleo(lgOleoDef *oleo);
void lg_default_tyre(lgTyreDef *tyre);
void lg_default_gear(lgGearDef *gear);
void lg_default_model(lgModelDef *model);
void lg_default_scenario(lgScenarioDef *scenario);

/* Link mass and principal inertias about its centre (axis along the link). */
double lg_link_mass_kg(const lgLinkDef *link);

#endif
