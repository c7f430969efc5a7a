/* lgsim.h - public API of the lgsim landing-gear simulation library.
 *
 * A simulation is made from a scenario file (which names its model file),
 * or from model and scenario text in memory (lg_sim_create_from_text).
 * The library owns everything it creates; lg_sim_destroy frees it all.
 * A host flight simulator calls lg_sim_step once per host frame (e.g. 1/60 s)
 * and the library sub-steps the gear at the scenario's dt_s. The lgsim CLI is
 * one client of this header. Units: SI, angles in degrees where named _deg. */
#ifndef LGSIM_H
#define LGSIM_H

#include <stdbool.h>
#include <stdio.h>

#include "base/lg_base.h" /* status codes, lgError, limits */

typedef struct lgSim lgSim;

/* Load SCENARIO (and its model), apply "PATH=VALUE" overrides, build the ODE
 * world. Returns NULL and fills err (status LG_BAD_INPUT) on bad input. */
lgSim *lg_sim_create(const char *scenario_path, const char *const *sets, int set_count, lgError *err);
void lg_sim_destroy(lgSim *sim);
/* The checks lg_sim_create makes of a scenario, its model and the --set
 * values, without building the simulation: LG_OK, or LG_BAD_INPUT with
 * "FILE:LINE: ..." (or "--set PATH=VALUE: ...") in err. Cheap: a study
 * checks every value it will vary before it runs a case. */
int lg_scenario_check(const char *scenario_path, const char *const *sets, int set_count, lgError *err);

/* ---- Models from memory and the library's version ----
 * A simulation from libconfig text instead of files: scenario_text is the
 * scenario (what a scenario file holds); model_text, when not NULL, is its
 * model (what a model file holds) and is used instead of the file the
 * scenario's model key names (the key may then be left out). With
 * model_text NULL the model key names a file, from the working directory;
 * so do other relative paths in the text (deck.history_file). Messages name
 * the text as "<scenario text>:LINE: ..." and "<model text>:LINE: ..." in
 * place of FILE:LINE; an @include in text is refused (LG_BAD_INPUT: text
 * has no folder to resolve it from). The texts are read during the call
 * only; otherwise as lg_sim_create and lg_scenario_check. */
lgSim *lg_sim_create_from_text(const char *model_text, const char *scenario_text, const char *const *sets,
                               int set_count, lgError *err);
int lg_scenario_check_text(const char *model_text, const char *scenario_text, const char *const *sets, int set_count,
                           lgError *err);
/* The library's release, LG_VERSION of the header it was built with (a host
 * linked to the shared library may compare the two). */
const char *lg_version(void);
/* ---- end of models from memory ---- */

/* Advance by host_dt_s in sub-steps of the scenario's dt_s. Returns LG_OK,
 * or LG_OUT_OF_RANGE with err naming the time and the element. */
int lg_sim_step(lgSim *sim, double host_dt_s, lgError *err);
/* One gear sub-step of dt_s (what lg_sim_step repeats). */
int lg_sim_substep(lgSim *sim, lgError *err);
double lg_sim_dt_s(const lgSim *sim);
double lg_sim_duration_s(const lgSim *sim);
/* Wall time spent stepping so far, s. */
double lg_sim_wall_s(const lgSim *sim);
/* True once the run has ended (duration reached, belly strike, stopped). */
bool lg_sim_finished(const lgSim *sim);
double lg_sim_time_s(const lgSim *sim);
long lg_sim_step_count(const lgSim *sim);

/* An external wrench from an embedding host, in body axes at the CG, held
 * until changed (e.g. the host's aerodynamic forces). */
void lg_sim_set_external_wrench(lgSim *sim, const double force_n[3], const double moment_nm[3]);

/* ==== Runtime commands (pilot and system inputs) ==========================
 * A host sets the brakes, steering, gear, actuators, hook and arresting
 * wire while it steps. A command holds until the next one of its channel.
 * It takes effect at the next step: the forces of the step from the current
 * time t were set when t was reached, so it acts from t + dt_s on. The
 * scenario's `commands` list gives the same commands at times t_s (they act
 * from t_s + dt_s too, so a recorded input replays exactly).
 * Precedence: a channel follows its scenario schedule (braking.pedal,
 * steering.angle_deg, gear_commands) until a command sets it; once the host
 * has commanded a channel, the scenario's commands no longer reach it.
 * Errors (LG_BAD_INPUT, the channel unchanged): a value NaN or outside its
 * range, an unknown gear, a gear or model that cannot take the command. */
typedef enum lgCommandKind {
    LG_COMMAND_BRAKE_LEFT = 0,     /* value 0 .. 1: the left pedal, the brakes of the gears at hinge y < 0 */
    LG_COMMAND_BRAKE_RIGHT,        /* value 0 .. 1: the right pedal, gears at y > 0 (centreline: the mean) */
    LG_COMMAND_PARKING_BRAKE,      /* value 1 set (full pressure, anti-skid bypassed), 0 released */
    LG_COMMAND_STEER_ANGLE_DEG,    /* value deg, + wheel right, within steering.max_angle_deg */
    LG_COMMAND_TILLER,             /* value -1 .. 1 of the gear's steering.max_angle_deg (the same channel) */
    LG_COMMAND_STEERING_MODE,      /* value LG_STEERING_STEERED or LG_STEERING_CASTORING (a gear with a swivel) */
    LG_COMMAND_GEAR,               /* value LG_GEAR_EXTEND, _RETRACT, _HOLD (hydraulic jack), _UNLOCK (down-lock) */
    LG_COMMAND_ACTUATOR_FORCE_N,   /* value N >= 0: a constant-law actuator's force */
    LG_COMMAND_SUPPLY_PRESSURE_PA, /* value Pa: a hydraulic jack's supply, return_pressure_pa .. < relief */
    LG_COMMAND_HOOK,               /* value LG_HOOK_DOWN (can engage) or LG_HOOK_UP (see docs/embedding.md) */
    LG_COMMAND_ARRESTING_WIRE,     /* value LG_WIRE_ARMED or LG_WIRE_SLACK (the engine pays out freely) */
    LG_COMMAND_KINDS
} lgCommandKind;
enum { LG_STEERING_STEERED = 1, LG_STEERING_CASTORING = 2 };
enum { LG_GEAR_EXTEND = 0, LG_GEAR_RETRACT = 1, LG_GEAR_HOLD = 2, LG_GEAR_UNLOCK = 3 };
enum { LG_HOOK_UP = 0, LG_HOOK_DOWN = 1 };
enum { LG_WIRE_SLACK = 0, LG_WIRE_ARMED = 1 };

typedef struct lgCommand {
    lgCommandKind kind;
    const char *gear; /* steering, gear, actuator and supply kinds: a gear's name, NULL or "" = every gear
                       * that can take it; NULL for the others */
    double value;     /* in the kind's unit */
} lgCommand;

/* Queue a command for the next step: LG_OK, or LG_BAD_INPUT with err saying why. */
int lg_sim_command(lgSim *sim, const lgCommand *command, lgError *err);
/* The kind's key in a scenario's commands entry ("brake_left", ...); NULL if none. */
const char *lg_command_kind_name(lgCommandKind kind);
/* ==== end of runtime commands ============================================ */

/* Ground reactions and sensors a host reads after each step. */
typedef struct lgGearState {
    const char *name;
    double wheel_height_m;
    double strut_angle_deg;
    double stroke_m;
    double bearing_force_n;
    double tyre_normal_n, tyre_longitudinal_n, tyre_lateral_n;
    double slip_ratio;
    double wheel_speed_radps;
    double steer_angle_deg;     /* swivel angle, + wheel to the right; 0 without a swivel */
    double brake_pressure_pa;
    bool in_contact;
    bool collapsed;
} lgGearState;

int lg_sim_gear_count(const lgSim *sim);
void lg_sim_gear_state(const lgSim *sim, int gear_index, lgGearState *out);

/* The airframe's state (earth axes x along the runway, y right, z down). */
typedef struct lgAirframeState {
    double position_m[3], velocity_mps[3];
    double roll_deg, pitch_deg, yaw_deg;
    double rates_dps[3];        /* body rates p, q, r */
    double deck_height_m;       /* height of the CG above the deck */
    double deck_up_speed_mps;   /* vertical speed (+ up) of the deck point below the CG */
} lgAirframeState;

void lg_sim_airframe_state(const lgSim *sim, lgAirframeState *out);

/* Per-gear figures of the run so far (those of summary.json). */
typedef struct lgGearSummary {
    const char *name;
    bool touched;
    double touchdown_s, touchdown_sink_mps;
    double max_stroke_m, max_strut_angle_deg, max_tyre_deflection_m;
    double peak_bearing_force_n, bearing_preload_n; /* preload: just before touchdown */
    double peak_tyre_normal_n, peak_tyre_longitudinal_n, peak_tyre_lateral_n;
    double peak_actuator_force_n, peak_oleo_force_n;
    /* when each peak was reached, s */
    double max_stroke_s, max_strut_angle_s, max_tyre_deflection_s, peak_bearing_force_s, peak_tyre_normal_s,
        peak_tyre_longitudinal_s, peak_tyre_lateral_s, peak_actuator_force_s, peak_oleo_force_s;
    /* the wheel's load on its axle along its heading, parallel to the surface:
     * aft (spin-up drag) and forward (spring-back) */
    double peak_drag_aft_n, peak_drag_aft_s, peak_spring_back_n, peak_spring_back_s;
    double oleo_energy_j, tyre_energy_j, input_energy_j; /* drop-test energy balance */
    double shock_absorber_efficiency;
    /* the landing impact: the oleo's first compression stroke after touchdown
     * (what a landing's peaks compare on; the run's maxima may be the static settle) */
    double impact_stroke_m, impact_bearing_force_n;
    double impact_stroke_s, impact_bearing_force_s; /* when */
    double slip_in_band_fraction;       /* braked time with the slip within 0.08 of the anti-skid target */
    /* gear walk (braked gears): the fore-aft load's oscillation at the axle while braking, and the brake
     * pressure's (the anti-skid cycle); frequencies 0 when no oscillation was found */
    double gear_walk_frequency_hz, gear_walk_amplitude_n;
    double antiskid_frequency_hz, antiskid_amplitude_pa;
    double leg_walk_frequency_hz, leg_walk_amplitude_m; /* the axle's fore-aft motion relative to the airframe */
    bool gear_walk_coupled;             /* the leg's motion and the anti-skid cycle found within 10% of each other */
    bool braked;                        /* the gear has a brake */
    double braked_time_s;               /* time braked with the wheel on the ground */
    double knee_offset_deg;             /* side stay's knee off dead centre when deployed */
    bool collapsed;                     /* past the collapse angle without a retract command */
    double collapse_s;                  /* NAN unless collapsed */
    bool bottomed;                      /* the tyre went beyond its bottoming deflection */
    bool oleo_bottomed;                 /* the oleo reached its stroke, bearing on the bottom-out stop */
    /* the side stay's down-lock (has_lock) */
    bool has_lock;
    bool lock_locked_at_end;
    double lock_unlocked_s;             /* first unlock; NAN if never */
    double lock_peak_load_n;            /* largest breaking load carried while locked */
    double lock_peak_load_s;            /* when */
    double lock_capacity_n;
    double lock_margin;                 /* capacity / peak - 1; NAN when no breaking load acted */
    /* a hydraulic actuator (hydraulic) */
    bool hydraulic;
    double peak_head_pressure_pa, peak_annulus_pressure_pa, peak_jack_pressure_pa; /* the last: the larger */
    double peak_jack_pressure_s;        /* when the larger was reached */
    double peak_head_pressure_s, peak_annulus_pressure_s; /* when each chamber's was */
    bool relief_opened;                 /* a chamber reached its relief setting */
    double min_jack_extension_m, max_jack_extension_m;
    /* retraction and extension (stowable: the gear has a stowed_angle_deg) */
    bool stowable;
    double stowed_angle_deg;
    bool stowed;                        /* the stowed angle was reached after a retract command */
    double retract_commanded_s, stowed_s, retraction_time_s;   /* NAN where not reached */
    double extend_commanded_s, deployed_s, extension_time_s;   /* extend after stowing; NAN where not reached */
} lgGearSummary;

/* Run figures of summary.json. Distances in deck axes; NAN where not reached. */
typedef struct lgRunSummary {
    double distance_m, stopping_distance_m, brake_start_s, stop_s, final_speed_mps;
    double displacement_m, horizontal_displacement_m;
    bool arresting;             /* the scenario has an arresting gear */
    bool hook_engaged;
    double hook_engage_s, hook_max_runout_m, hook_peak_force_n;
    bool drop_test;             /* a drop test of one gear on a carriage */
    double carriage_mass_kg, sink_speed_mps; /* drop test: carriage and initial sink speed */
} lgRunSummary;

void lg_sim_run_summary(const lgSim *sim, lgRunSummary *out);

void lg_sim_gear_summary(const lgSim *sim, int gear_index, lgGearSummary *out);
/* "duration", "belly_strike", "stopped", or "collapsed" (a quasi-static case whose gear folded) */
const char *lg_sim_end_reason(const lgSim *sim);

/* Collapse verdict of the run so far, and the names of the scenario and model. */
bool lg_sim_collapsed(const lgSim *sim);
const char *lg_sim_scenario_name(const lgSim *sim);
const char *lg_sim_model_name(const lgSim *sim);

/* ODE's warnings over the run (a step that ODE's solver flagged, such as
 * "LCP internal error", and then completed): their count; the first
 * LG_SOLVER_MESSAGES_MAX are kept with the time of their step, index 0 ..
 * min(count, max) - 1 (text and t_s may be NULL). */
#define LG_SOLVER_MESSAGES_MAX 8
int lg_sim_solver_messages(const lgSim *sim, int index, double *t_s, const char **text);

/* What a study needs to set up ground-load cases (lgsim loads): the model's
 * design data and each gear's geometry as the simulation stands. */
typedef enum lgLoadComponent {
    LG_LOAD_VERTICAL, /* at the axle */
    LG_LOAD_DRAG,
    LG_LOAD_SIDE,
    LG_LOAD_BEARING,  /* strut-to-airframe hinge */
    LG_LOAD_SIDE_STAY,
    LG_LOAD_ACTUATOR,
    LG_LOAD_LOCK,
    LG_LOAD_OLEO,
    LG_LOAD_COMPONENTS
} lgLoadComponent;

#define LG_MODEL_CONTACT_POINTS_MAX 16

typedef struct lgModelInfo {
    const char *name, *path;
    double mass_kg;                      /* airframe.mass_kg: the whole vehicle */
    double collapse_angle_deg;           /* a strut beyond this angle from deployed counts as collapsed */
    double inertia_kgm2[4];              /* ixx, iyy, izz, ixz about the CG */
    bool loads_present;                  /* the model has a loads group */
    int loads_line;                      /* its line in the model file */
    double landing_mass_kg, takeoff_mass_kg, ramp_mass_kg; /* ramp: takeoff when not given */
    double vl1_mps, vl2_mps, tail_down_pitch_deg;          /* tail-down 0: not given */
    int contact_point_count;             /* airframe points that can strike the surface */
    double contact_points_m[LG_MODEL_CONTACT_POINTS_MAX][3]; /* body axes from the CG */
    /* the airframe body alone (the vehicle less its gear bodies): its mass and
     * its CG in body axes, about the model's reference point */
    double airframe_body_mass_kg, airframe_body_cg_m[3];
} lgModelInfo;
void lg_sim_model_info(const lgSim *sim, lgModelInfo *out);

typedef struct lgGearInfo {
    const char *name;
    double contact_point_m[3];  /* lowest point of the unloaded tyre now, body axes from the CG */
    double tyre_radius_m, oleo_stroke_m, unsprung_mass_kg;
    bool braked, side_stay, lock;
    bool actuator_constant;     /* actuator.law = constant: its force is an input */
    double actuator_force_n;    /* that force (constant law) */
    double brake_torque_nm;     /* the brake's largest torque (max pressure); 0 without a brake */
    double allowable[LG_LOAD_COMPONENTS]; /* the model's allowables (N); 0 = none given */
    double allowable_torque_link_nm;      /* the torque link's allowable torsion (N m); 0 = none given */
    bool swivel;                /* a fork on a swivel: steering.mode steered or castoring */
    bool steered;               /* steering.mode = steered: a steering actuator turns the swivel */
    double swivel_limit_deg;    /* the swivel's travel either side (steering.max_angle_deg); 0 without a swivel */
    double steering_torque_nm;  /* the steering actuator's largest torque (steering.torque_nm); 0 unless steered */
} lgGearInfo;
void lg_sim_gear_info(const lgSim *sim, int gear_index, lgGearInfo *out);

/* The swivel's linearisation in a steady straight roll (lgsim shimmy takes
 * the roll from the run: its means after the release): central
 * differences of the force laws the simulation steps (the torque link
 * through its free play, the shimmy damper, the tyre's lateral relaxation
 * and aligning moment, the strut's bending spring-damper:
 * laws/lg_swivel_roll.h), the airframe held, and the eigenvalues by
 * LAPACK's dgeev. States: the swivel angle (rad), its rate (rad/s) and the
 * tyre's side force (N); and, when the strut bends laterally (a single-bar
 * gear folding fore-aft with strut_bending), the strut's lateral bending
 * angle at its root (rad, + moving the wheel right) and its rate, with the
 * gear's masses, the root-to-contact lever and the wheel's spin momentum
 * taken from the bodies at the roll's stroke. The trail is the contact
 * point's distance behind the swivel axis, perpendicular to it: the
 * model's trail plus (R - deflection) sin(tilt), the swivel axis tilted
 * fore-aft by the airframe's pitch (bottom forward when nose up) and by
 * the strut's own axis in the airframe (its seat on its deployed stop). */
typedef struct lgSteadyRoll {
    double speed_mps;           /* > 0 */
    double normal_n;            /* the tyre's load, > 0 */
    double deflection_m;        /* the tyre's radial deflection */
    double stroke_m;            /* the oleo's stroke */
    double pitch_deg;           /* the airframe's pitch relative to the surface, + nose up */
} lgSteadyRoll;
#define LG_SWIVEL_MODES_MAX_STATES 5
typedef struct lgSwivelModes {
    int n_states;               /* 3 on a rigid mount, 5 with the strut's lateral bending */
    double a[LG_SWIVEL_MODES_MAX_STATES * LG_SWIVEL_MODES_MAX_STATES]; /* n x n, row major */
    double re[LG_SWIVEL_MODES_MAX_STATES], im[LG_SWIVEL_MODES_MAX_STATES]; /* eigenvalues (1/s), by decreasing real part */
    bool oscillatory;           /* a complex pair led by the swivel angle: the shimmy mode */
    double frequency_hz, damping_ratio, growth_per_s; /* of that pair (NaN if none) */
    bool bending;               /* the five-state model */
    double bending_frequency_hz, bending_damping_ratio; /* the pair led by the strut's bending (NaN if none) */
    /* the bending's parameters as taken from the bodies (0 without it) */
    double bending_inertia_kgm2;   /* the gear below the root about the bending axis */
    double coupling_kgm2;          /* the swivelling masses' product of inertia with the bending */
    double contact_lever_m;        /* the root to the contact point */
    double spin_momentum_nms;      /* the wheel's spin angular momentum across the swivel and bending axes */
    double trail_m;                /* the contact point behind the swivel axis, perpendicular to it */
} lgSwivelModes;
/* 0; -1 when the gear has no swivel that moves (fixed, or steered rigidly by
 * its motor), the roll is not one (speed or load not > 0) or LAPACK fails. */
int lg_sim_swivel_modes(const lgSim *sim, int gear_index, const lgSteadyRoll *roll, lgSwivelModes *out);

/* Airframe contact with the surface: the first point that struck and when
 * (NULL if none). */
const char *lg_sim_belly_strike(const lgSim *sim, double *t_s);

/* ---- Channels: the one table of recorded quantities ----
 * Every quantity a run records is a channel with a name (units in the name,
 * e.g. "left_main.stroke_m"), a unit and a meaning. Two sets: the time
 * series (timeseries.csv, plots) and the body states the renderer needs
 * (states.csv). The CSV writer, the plot command, the docs and an embedding
 * host all read this table. */
typedef enum lgChannelSet { LG_SERIES = 0, LG_STATES = 1 } lgChannelSet;
#define LG_CHANNEL_SETS 2

typedef struct lgChannelInfo {
    const char *name;    /* full name, e.g. "airframe.p_dps" */
    const char *unit;    /* "m", "N", "deg/s", "-" for a ratio */
    const char *meaning; /* one line */
} lgChannelInfo;

int lg_sim_channel_count(const lgSim *sim, lgChannelSet set);
void lg_sim_channel_info(const lgSim *sim, lgChannelSet set, int index, lgChannelInfo *out);
/* The unit of a channel of any run by its name ("left_main.stroke_m" ->
 * "m"), from the table; NULL for a name the table does not know. */
const char *lg_channel_unit(const char *name);
/* The index of a channel by name, -1 if none. */
int lg_sim_channel_find(const lgSim *sim, lgChannelSet set, const char *name);
/* Every channel of a set at the current state (values has room for the count). */
void lg_sim_channel_values(const lgSim *sim, lgChannelSet set, double *values);

/* The sample record: while stepping, the step hands each due sample to a
 * recorder: the set, the time and one value per channel. A sample is taken
 * with the forces of its own time, every interval_s of simulated time (0 =
 * every step; an interval < 0 turns that set off), and once more at the end. */
typedef void (*lgSampleFn)(void *user, lgChannelSet set, double t_s, const double *values, int count);
void lg_sim_set_recorder(lgSim *sim, const double interval_s[LG_CHANNEL_SETS], lgSampleFn fn, void *user);
/* The scenario's output interval (output_interval_s, or dt_s when unset). */
double lg_sim_output_interval_s(const lgSim *sim);

/* ---- Scene: what a renderer needs to draw the run ---- */
typedef enum lgBodyShape { LG_SHAPE_AIRFRAME, LG_SHAPE_CYLINDER, LG_SHAPE_BOX, LG_SHAPE_WHEEL } lgBodyShape;

typedef struct lgBodyInfo {
    char name[96];          /* "left_main.strut"; the pose columns in states.csv use it */
    char gear[64];          /* "" for the airframe */
    const char *role;       /* "airframe", "strut", "piston", "wheel", "link" */
    lgBodyShape shape;
    double radius_m, length_m, width_m;
    double size_m[3];       /* box */
    double axis[3];         /* long axis in the body's own frame */
} lgBodyInfo;

/* A lifting surface of the parametric airframe (model airframe.shape): a
 * trapezoid, body axes about the reference point; a fin's span is its height
 * and its dihedral its cant. */
typedef struct lgSurfaceShapeInfo {
    bool present;
    double span_m, root_chord_m, tip_chord_m, sweep_deg, root_x_m, y_m, z_m, dihedral_deg;
    int count;
} lgSurfaceShapeInfo;

typedef struct lgSceneInfo {
    const char *surface_kind;  /* "runway", "deck" (a ship) or "platform" (drop test) */
    double surface_friction;
    double airframe_length_m, airframe_span_m, airframe_height_m, airframe_nose_x_m;
    bool carriage;             /* drop test: the airframe body is a carriage */
    int body_count;            /* the airframe and every gear body (not the deck) */
    int obstacle_count;
    /* how the airframe is drawn: a mesh file (its resolved path; "" = none),
     * else a fuselage of revolution with the surfaces present; body axes
     * about the model's reference point */
    const char *airframe_mesh_path;
    double fuselage_length_m, fuselage_diameter_m, fuselage_nose_x_m;
    lgSurfaceShapeInfo wing, horizontal_tail, vertical_tail;
    double airframe_body_cg_m[3]; /* the airframe body's origin (its CG), body axes about the reference point */
    /* the tailhook (model hook) and the cross-deck pendant (scenario arresting_gear) */
    bool hook;
    double hook_pivot_m[3], hook_point_m[3];
    bool arresting;
    double pendant_x_m, pendant_height_m; /* deck axes */
} lgSceneInfo;

#define LG_OBSTACLE_SECTION_POINTS 33
typedef struct lgObstacleInfo {
    char name[64];
    double y_min_m, y_max_m;                       /* across the deck */
    double section_m[LG_OBSTACLE_SECTION_POINTS][2]; /* (x, height) along the top, deck axes */
} lgObstacleInfo;

void lg_sim_scene(const lgSim *sim, lgSceneInfo *out);
void lg_sim_body_info(const lgSim *sim, int index, lgBodyInfo *out);
void lg_sim_obstacle_info(const lgSim *sim, int index, lgObstacleInfo *out);

/* ---- Running a scenario to its end with its files (src/io/) ---- */
typedef enum lgOutputs {
    LG_OUTPUTS_ALL = 0,     /* summary.json, timeseries.csv, states.csv, scene.json */
    LG_OUTPUTS_SERIES = 1,  /* summary.json, timeseries.csv */
    LG_OUTPUTS_SUMMARY = 2  /* summary.json only */
} lgOutputs;

typedef struct lgRunOptions {
    const char *out_dir;      /* NULL: out/<scenario name>/ */
    lgOutputs outputs;
    double series_interval_s; /* timeseries.csv row interval; 0 = the scenario's output_interval_s */
    double states_interval_s; /* states.csv row interval; 0 = 1/60 s (twice the default frame rate) */
    bool dir_locked;          /* the caller holds the folder's lock (lgsim's CLI, over the run, plots and frames);
                               * false: the run takes it (DIR/.lgsim.lock): a second run into the same folder is
                               * refused, LG_BAD_INPUT "DIR is in use by another lgsim run (pid N)" */
} lgRunOptions;

/* Run the whole scenario, writing the files the options ask for. Returns
 * LG_OK, LG_BAD_INPUT (cannot write) or LG_OUT_OF_RANGE; on LG_OUT_OF_RANGE
 * the samples so far go to DIR/timeseries.partial.csv and the reason to
 * DIR/error.txt; no summary.json is written. */
int lg_sim_run_with(lgSim *sim, const lgRunOptions *options, lgError *err);
/* lg_sim_run_with every output into out_dir. */
int lg_sim_run(lgSim *sim, const char *out_dir, lgError *err);
/* The folder a run writes to: out_dir, or out/<scenario name> when NULL. */
int lg_run_output_dir(const lgSim *sim, const char *out_dir, char *path, int path_size, lgError *err);
/* A short human summary of a finished run. */
void lg_sim_print_summary(const lgSim *sim, FILE *to);
/* The reference of the outputs, as markdown (docs/reference/outputs.md):
 * every channel of both sets (<gear> and <body> standing for each gear and
 * body) and every summary.json key. The first part alone: */
void lg_outputs_reference_markdown(FILE *to);
void lg_channels_reference_markdown(FILE *to);
/* ------------------------------------------------------------------ */
/* Host flight simulator: ground-reactions mode and the surface (lg_host.c)
 *
 * In ground-reactions mode the host owns the airframe: each frame it sets
 * the airframe's state, lgsim moves its airframe body kinematically to it
 * (the gear bodies are carried along rigidly, keeping their motion relative
 * to the airframe), sub-steps the gear mechanisms, which stay fully dynamic,
 * and hands back the loads the gear puts on the airframe. The scenario's
 * own airframe loads (lift, drag, gust, side force) and the host wrench are
 * then not applied: the host owns them. Earth axes: x along the runway, y
 * right, z down; body axes: x forward, y right, z down. */
typedef struct lgHostAirframe {
    double position_m[3];               /* the body-axes origin (the model's reference point, its CG), earth */
    double quaternion[4];               /* w, x, y, z: body axes to earth axes (normalised by lgsim) */
    double velocity_mps[3];             /* of the body-axes origin, earth axes */
    double angular_velocity_radps[3];   /* earth axes */
    bool has_accelerations;             /* false: the velocities are held over the frame */
    double acceleration_mps2[3];        /* of the origin, earth axes, held over the frame */
    double angular_acceleration_radps2[3];
} lgHostAirframe;

/* Switch to ground-reactions mode; moments are reported about
 * reference_point_body_m (body axes, about the model's reference point;
 * NULL = the reference point itself). LG_BAD_INPUT for a drop test or a
 * quasi-static case (no free airframe) or a non-finite point. */
int lg_sim_use_host_airframe(lgSim *sim, const double reference_point_body_m[3], lgError *err);
bool lg_sim_host_airframe(const lgSim *sim);
/* The host's airframe state at the current time; takes effect at once (the
 * forces already prepared for the next step are those of lgsim's own
 * prediction of the pose, one step's difference). LG_BAD_INPUT when not in
 * ground-reactions mode or for a non-finite value or a zero quaternion. */
int lg_sim_set_host_airframe(lgSim *sim, const lgHostAirframe *state, lgError *err);
/* lgsim's airframe state in the same form (either mode): what a host that
 * follows lgsim's own airframe reads; the accelerations are those of the
 * last step. */
void lg_sim_airframe_motion(const lgSim *sim, lgHostAirframe *out);

/* The gear's loads on the airframe, averaged over the sub-steps of the last
 * lg_sim_step (or the last lg_sim_substep), in either mode:
 *  - force/moment: the wrench the gear puts on the airframe through its
 *    attachments (bearing and stay joints, actuators, stops) and the hook:
 *    what a host airframe whose mass excludes the gear bodies takes
 *    (lg_sim_model_info gives the airframe body's mass);
 *  - contact force/moment: the tyre and hook forces alone, at their contact
 *    points: what a host whose rigid body carries the gear's mass takes
 *    (it then omits the gear's own inertia and the motion of its parts).
 * Body axes, moments about the reference point. */
typedef struct lgGroundReactions {
    double force_body_n[3], moment_body_nm[3];
    double contact_force_body_n[3], contact_moment_body_nm[3];
    int substeps;                       /* sub-steps averaged */
} lgGroundReactions;
void lg_sim_ground_reactions(const lgSim *sim, lgGroundReactions *out);

/* A host's surface under a tyre, in place of the scenario's deck plane,
 * friction and patches: called before each sub-step for each gear with the
 * wheel centre (earth axes); fills the surface point nearest below it, the
 * surface's upward unit normal (earth axes: (0, 0, -1) for level ground),
 * the tyre-surface friction coefficient and the surface's velocity there.
 * Returns 0, or non-zero for "no surface here" (the tyre is then free).
 * A sample with a non-finite value, a normal less than 0.2 up (a slope
 * beyond 78 deg) or a friction outside 0..5 ends the run (LG_OUT_OF_RANGE).
 * The scenario's obstacles still act; the belly-strike check keeps the
 * scenario's deck. */
typedef struct lgSurfaceSample {
    double point_m[3];
    double normal_up[3];
    double friction;
    double velocity_mps[3];
} lgSurfaceSample;
typedef int (*lgSurfaceFn)(void *user, int gear_index, const double wheel_centre_m[3], lgSurfaceSample *out);
/* NULL fn restores the scenario's surface. */
void lg_sim_set_surface(lgSim *sim, lgSurfaceFn fn, void *user);
/* ------------------------------------------------------------------ */

/* lgsim's release (lgsim --version). */
#define LG_VERSION "0.1.0"

/* summary.json's and scene.json's format version. */
#define LG_SUMMARY_FORMAT_VERSION 1
#define LG_SCENE_FORMAT_VERSION 1

#endif
