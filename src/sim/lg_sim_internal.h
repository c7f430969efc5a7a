/* lg_sim_internal.h - the simulation's internals, shared by the files of src/sim/.
 *
 * ODE handles live inside our structs. Every force law is a force element:
 * a small struct whose first member is lgElement, with a const class table
 * holding its apply function, and the element's own state beside it (as
 * Chipmunk's constraints carry class + data). The step (lg_step.c) is a
 * pipeline of named stages; the forces stage calls every element's apply
 * before each dWorldStep (ODE clears its force accumulators every step).
 * Nothing here knows about files: outputs are a client of lgsim.h. */
#ifndef LG_SIM_INTERNAL_H
#define LG_SIM_INTERNAL_H

#include <ode/ode.h>

#include "geom/lg_obstacle.h"
#include "laws/lg_actuator.h"
#include "laws/lg_brake.h"
#include "laws/lg_oscillation.h"
#include "laws/lg_deck_motion.h"
#include "laws/lg_lock.h"
#include "lgsim.h"
#include "model/lg_model.h"
#include "laws/lg_tyre_limits.h"
#include "base/lg_clock.h"
#include "base/lg_math.h"

typedef struct lgSim lgSim;
typedef struct lgElement lgElement;

/* The airframe's pose: body -> world rotation (row-major) and the world
 * position of the body-axes origin (the vehicle CG). */
typedef struct lgPose {
    double r[9];
    lgVec3 p;
} lgPose;

typedef struct lgElementClass {
    const char *kind;                              /* "oleo", "tyre", "actuator", "airframe_loads" */
    void (*apply)(lgElement *element, lgSim *sim); /* add this step's forces; NULL: none */
    /* after the integration: advance the element's own state by the motion
     * of the step just taken (the jack's pressures, the lock's phase); NULL: none */
    void (*commit)(lgElement *element, lgSim *sim);
    bool settles;                                  /* acts while the mechanism settles before t = 0 */
} lgElementClass;

struct lgElement {
    const lgElementClass *cls;
    int gear_index; /* -1 for airframe elements */
};

/* What each gear's sensors read this step (updated before the forces). */
typedef struct lgGearSensors {
    double wheel_height_m;     /* lowest point of the unloaded tyre above the surface */
    double strut_angle_deg;    /* strut to airframe, 0 = deployed, + folding */
    double stroke_m, stroke_rate_mps;
    double oleo_force_n;
    double bearing_force_n;    /* strut-to-airframe hinge load (joint feedback), previous step */
    double bearing_body_n[3];  /* its components in body axes, force on the airframe */
    double lock_peak_load_n;   /* the lock's peak so far (its time in the lock element) */
    double stay_force_n;       /* the side stay's load at its airframe ball joint B (four-bar), last step */
    double torque_link_nm;     /* torsion about the strut axis that the torque link carries (the oleo slider's
                                * constraint torque on the sliding part, + about the slider axis), previous step */
    double axle_drag_n;        /* the wheel's load on its axle along the wheel's heading in the surface
                                * plane, previous step: - aft (drag), + forward */
    double axle_side_n;        /* that load across the heading in the surface plane, + to the wheel's right */
    double axle_fore_m;        /* the axle's body-x position from the airframe's origin: the leg's fore-aft bending moves it */
    double tyre_normal_n, tyre_longitudinal_n, tyre_lateral_n;
    double tyre_deflection_m;
    double slip_ratio, slip_angle_deg;
    double wheel_speed_radps;  /* spin relative to the axle, + rolling forward */
    double actuator_force_n, actuator_length_m;
    double contact_world_m[3];
    double tyre_force_world_n[3];
    double actuator_a_world_m[3], actuator_b_world_m[3];
    double sink_speed_mps;     /* wheel-centre speed toward the surface */
    /* hydraulic actuator: the jack's extension and rate and its chamber pressures at t */
    double jack_extension_m, jack_rate_mps;
    double jack_head_pressure_pa, jack_annulus_pressure_pa;
    /* down-lock: the breaking load it carries (0 when not locked) and its phase (lgLockPhase) */
    double lock_load_n;
    int lock_phase;
} lgGearSensors;

typedef struct lgGearResults {
    bool touched;
    double touchdown_s;
    double touchdown_sink_mps;
    double max_stroke_m;
    double max_strut_angle_deg;
    double peak_bearing_force_n;
    double peak_tyre_normal_n, peak_tyre_longitudinal_n, peak_tyre_lateral_n;
    double peak_actuator_force_n;
    double peak_oleo_force_n;
    double max_tyre_deflection_m;
    double bearing_preload_n;
    /* when each peak was reached (the state's time) */
    double max_stroke_s, max_strut_angle_s, peak_bearing_force_s, peak_tyre_normal_s, peak_tyre_longitudinal_s,
        peak_tyre_lateral_s, peak_actuator_force_s, peak_oleo_force_s, max_tyre_deflection_s;
    /* the drag load at the axle (along the heading): aft (spin-up) and forward (spring-back) */
    double peak_drag_aft_n, peak_drag_aft_s, peak_spring_back_n, peak_spring_back_s;
    /* energy absorbed from touchdown until the airframe (drop-test carriage)
     * stops descending: the integrals of F ds for the oleo and the tyre */
    bool absorb_done;
    double oleo_energy_j, tyre_energy_j, absorb_travel_m;
    /* the oleo's first compression stroke, for the shock-absorber efficiency */
    bool first_stroke_done;
    double stroke_energy_j, first_stroke_max_m, first_stroke_peak_force_n;
    double first_stroke_peak_bearing_n; /* the landing impact's bearing peak (during the first stroke) */
    double first_stroke_max_s, first_stroke_peak_bearing_s; /* when */
    bool collapsed;
    double collapse_s;
    bool bottomed;             /* the tyre went beyond its bottoming deflection (the rim bore) */
    /* hydraulic actuator */
    double peak_head_pressure_pa, peak_annulus_pressure_pa, peak_jack_pressure_s;
    double peak_head_pressure_s, peak_annulus_pressure_s;
    bool relief_opened;
    double min_jack_extension_m, max_jack_extension_m;
    /* down-lock: first unlock (< 0: never) */
    double lock_unlocked_s;
    /* retraction and extension (< 0: not yet) */
    double stowed_s;   /* first time at the stowed angle after a retract command */
    double deployed_s; /* first time back at deployed after an extend that followed the stowing */
} lgGearResults;

/* What the gear's commands have set (scenario gear_commands). */
typedef struct lgGearCommandState {
    lgJackCommand valve;        /* the hydraulic jack's valve */
    bool unlock;                /* the down-lock's unlock actuator is pulling */
    bool retract_commanded;     /* a fold after this is commanded: no collapse */
    double retract_s;           /* first retract command, < 0 none */
    double extend_s;            /* first extend command after the stowed angle was reached, < 0 none */
    /* runtime commands (lg_commands.c): each channel's source (lgCommandSource) and value */
    unsigned char gear_src;     /* the valve and lock channel (extend, retract, hold, unlock) */
    unsigned char steer_src;    /* steering angle (or tiller); lg_src_schedule: steering.angle_deg */
    double steer_deg;
    unsigned char steer_mode_src;
    lgSteeringMode steer_mode;  /* steered or castoring (a gear with a swivel) */
    unsigned char force_src;
    double actuator_force_n;    /* constant-law actuator force */
    unsigned char supply_src;   /* the jack's supply pressure: in lgGear.jack */
} lgGearCommandState;

/* Who last set a command channel: the scenario's schedule (no command yet),
 * its `commands` list (or gear_commands), or the host (then the file's
 * commands no longer reach the channel). */
typedef enum lgCommandSource { lg_src_schedule = 0, lg_src_file = 1, lg_src_host = 2 } lgCommandSource;

typedef struct lgGear {
    const lgGearDef *def;
    dBodyID strut, extension, fork, wheel, stay_lower, stay_upper; /* stays 0 for single bar, fork 0 unless steerable */
    dJointID strut_hinge;             /* strut-airframe: a hinge, or a universal with the bending spring */
    dJointID slider, swivel, axle;
    dJointID stay_strut_joint, knee_hinge, stay_airframe_joint; /* universal, hinge, ball */
    bool strut_universal;
    bool stroke_held;                 /* a static case holds the oleo at a stroke (its slider's stops) */
    dBodyID axle_carrier;             /* the body the wheel spins on: fork or extension */
    dJointFeedback strut_hinge_feedback, stay_strut_feedback, knee_feedback, stay_airframe_feedback, axle_feedback;
    dJointFeedback slider_feedback;   /* the oleo's slider: its torque about the strut axis is the torque link's */
    double knee_straighten_sign;      /* +1: a + knee hinge angle straightens the knee */
    lgVec3 stay_lower_dir_b, stay_upper_dir_b; /* C->K and K->B at build */
    lgVec3 bend_axis_b;               /* the strut's bending axis out of the fold plane */
    /* body-axis geometry fixed at build time */
    lgVec3 hinge_b, strut_dir_b, fold_dir_b, fold_axis_b;
    lgVec3 actuator_airframe_b;       /* actuator end on the airframe */
    dBodyID actuator_body;            /* linkage body carrying the other end */
    lgVec3 actuator_local;            /* that end in the linkage body's frame */
    double knee_offset_deg;           /* side stay off dead centre at build */
    /* the actuator's length change per radian of fold at the deployed
     * geometry (< 0: the actuator shortens as the gear folds) */
    double actuator_length_per_fold_m;
    lgJackCommand deploy_valve, stow_valve; /* the jack's valve positions that deploy and stow the gear */
    double jack_retracted_length_m;   /* hydraulic: distance between the actuator's ends at zero extension */
    dJointID jack_damper;             /* hydraulic: a DBall row carrying the jack's step damping implicitly */
    lgGearCommandState command;
    lgJackDef jack;                   /* the jack's data as commanded (supply pressure): def->jack at first */
    int brake_side;                   /* the pedal its brake follows: -1 left (hinge y < 0), +1 right, 0 both */
    double braked_time_s, in_band_time_s; /* braking with the wheel on the ground, and of it inside the slip band */
    lgOscMeter walk_meter, antiskid_meter; /* gear walk: the axle's fore-aft load and the brake pressure while braking */
    lgOscMeter leg_meter;                  /* and the axle's fore-aft motion relative to the airframe (the leg's) */
    double unsprung_mass_kg;
    double steer_angle_deg;           /* swivel angle, + wheel heading to the right */
    lgGearSensors now;
    lgGearResults results;
} lgGear;

/* Force elements, each with its own state */
typedef struct lgOleoElement { lgElement base; } lgOleoElement;
typedef struct lgTyreElement {
    lgElement base;
    double lateral_force_n;           /* relaxation state: the lateral force (its patch deflection is -F / k) */
    double longitudinal_deflection_m; /* transient-slip state of the longitudinal force */
    double kinematic_slip;            /* (V - wR)/max(|V|, v_low), what the summary's slip band judges */
} lgTyreElement;
/* A quasi-static case's prescribed ground reaction on one gear (lg_static.c). */
typedef struct lgStaticReactionElement {
    lgElement base;
    const lgStaticReactionDef *def; /* NULL: the gear takes none */
    double twist_nm;                /* the pivoting twist applied, + about body z (nose right) */
} lgStaticReactionElement;
/* The actuator; a hydraulic jack keeps its chamber pressures. Over each
 * step the law's end force, linearised in the rate held over the step, is
 * split into an explicit force F1(v0) + c v0 and an implicit damper c on
 * the jack's rate (jack_damper), so the stiff column costs no step limit;
 * after the step the pressures are advanced with the step's own rate. */
typedef struct lgActuatorElement {
    lgElement base;
    lgJackState jack;                 /* chamber pressures at t (hydraulic) */
    double step_length_m, step_extension_m; /* at the start of the step being taken */
    lgJackCommand step_valve;
    bool relieved;                    /* the last step ended on a relief valve */
} lgActuatorElement;
/* The side stay's down-lock (four-bar gears with side_stay.lock). */
typedef struct lgLockElement {
    lgElement base;
    lgLockState state;
    bool rigid;                       /* the knee is held both ways */
    double peak_s;                    /* when the peak load was carried */
} lgLockElement;
/* The gear command schedule: the next command to take. */
typedef struct lgCommandsElement {
    lgElement base;
    int next;
} lgCommandsElement;
typedef struct lgAirframeLoads {
    lgElement base;
    lgVec3 wind_w;                    /* velocity of the air, world (earth) axes */
    /* this step's aerodynamics, for the outputs: wind-axis forces and the
     * air-relative state (0 in a drop test) */
    double lift_n, drag_n, side_n;
    double airspeed_mps, alpha_deg, beta_deg;
    lgVec3 applied_force_w, applied_torque_w; /* what it added to the airframe body this step (world, about its CG) */
} lgAirframeLoads;
typedef struct lgWheelBrake {
    double pressure_pa;               /* after the hydraulic lag */
    lgAntiSkidState antiskid;
} lgWheelBrake;
typedef struct lgBrakeSystem {
    lgElement base;
    lgSpeedReference reference;       /* aircraft speed estimated from the wheels */
    lgWheelBrake wheel[LG_MAX_GEARS]; /* by gear index; unused where a gear has no brake */
} lgBrakeSystem;
typedef struct lgSteeringElement {
    lgElement base;
    lgSteeringMode mode;              /* the swivel's set-up now: steered (driven) or castoring (damped, free) */
} lgSteeringElement;
typedef struct lgBendingElement { lgElement base; } lgBendingElement;
typedef struct lgGyroscopicElement {
    lgElement base;
    lgVec3 last_w_radps;        /* the wheel's angular velocity at the step before (world) */
    bool has_last;
} lgGyroscopicElement;
/* The swivel's torque link, free play and orifice damper (lg_swivel_sim.c). */
typedef struct lgSwivelElement {
    lgElement base;
    double actuator_deg;              /* steered: the steering actuator's angle, the link's zero */
    bool compliant;                   /* the torque link / orifice damper acts */
    bool holding;                     /* the kick is held (initial.swivel_release_s not reached) */
    double motor_vel, motor_fmax, motor_cfm; /* the swivel motor's parameters to restore at the release */
} lgSwivelElement;

/* Tailhook and arresting gear state. */
typedef struct lgHookElement {
    lgElement base;
    bool engaged;
    double engage_s;
    double catch_y_deck_m;  /* where across the deck the pendant was caught */
    double prev_x_deck_m;   /* hook point along deck x, previous step */
    double runout_m, runout_rate_mps, force_n;
    double peak_force_n, max_runout_m;
    lgVec3 applied_force_w, applied_at_w; /* the cable's pull this step and where it acts (world) */
    bool released;          /* came off the wire after a hook-up command (engaged is then false) */
} lgHookElement;

/* The host flight simulator's side (lg_host.c). */
#define LG_HOST_FEEDBACK_MAX (4 * LG_MAX_GEARS)
typedef struct lgHostSide {
    bool on;                          /* ground-reactions mode: the host owns the airframe */
    lgHostAirframe state;             /* the host's state at frame_t_s */
    double frame_t_s;
    lgVec3 reference_b;               /* the moments' reference point, body axes */
    dJointFeedback feedback[LG_HOST_FEEDBACK_MAX]; /* for gear attachments that have none of their own */
    int feedback_count;
    /* the gear attachments (joints between the airframe and a gear body), found after the build, and which
     * of each joint's two bodies is the airframe */
    const dJointFeedback *attachment[2 * LG_HOST_FEEDBACK_MAX];
    unsigned char attachment_side[2 * LG_HOST_FEEDBACK_MAX];
    int attachment_count;
    /* the step being taken: what the elements added to the airframe, its pose, the contact forces */
    lgVec3 step_force_w, step_torque_w, step_cg_w, step_ref_w, step_contact_force_w, step_contact_moment_w;
    double step_rotation[9];
    lgVec3 last_force_w;              /* the gear's force on the airframe over the last step, world */
    double sum[12];                   /* force, moment, contact force, contact moment (body axes), summed */
    int sum_count;
    char surface_error[256];          /* a bad sample from the host's surface: the step fails with it */
} lgHostSide;

/* The aircraft-level command channels and the queue of a host's commands
 * (lg_commands.c); the gears' own channels are in lgGearCommandState. */
#define LG_COMMAND_QUEUE_MAX 64
typedef struct lgQueuedCommand {
    lgCommandChannel channel;
    int gear;               /* gear index, -1: every gear that can take it */
    double value;
} lgQueuedCommand;
typedef struct lgCommandChannels {
    unsigned char pedal_src[2];
    double pedal[2];        /* left, right; lg_src_schedule: braking.pedal */
    unsigned char parking_src, hook_src, wire_src;
    bool parking, hook_down, wire_armed;
    int next;               /* the next entry of the scenario's commands */
    int queued;             /* a host's commands since the last forces stage */
    lgQueuedCommand queue[LG_COMMAND_QUEUE_MAX];
} lgCommandChannels;

struct lgSim {
    lgScenarioDef def;
    dWorldID world;
    dThreadingImplementationID world_threading; /* the world's own, so a failed step's jobs die with it */
    bool world_failed;         /* a step failed inside ODE: the world is not stepped again */
    dBodyID airframe;
    dBodyID deck;              /* kinematic body carrying the landing surface */
    dJointID drop_rail;        /* drop test: the carriage's vertical slider to the world */
    dJointID fixture;          /* static case: the airframe's fixed joint to the world */
    dJointFeedback fixture_feedback;
    double fixture_force_b[3], fixture_moment_b[3]; /* its load on the airframe, body axes, moment about the CG */
    double total_mass_kg;
    lgVec3 airframe_cg_b;      /* the airframe body's CG in body axes (about the vehicle CG) */
    lgPose build_pose;         /* the airframe's pose at build */
    int gear_count;
    lgGear gears[LG_MAX_GEARS];
    int element_count;
    lgElement *elements[12 * LG_MAX_GEARS + 5];
    lgCommandsElement commands;
    lgCommandChannels cmd;
    lgOleoElement oleo_elements[LG_MAX_GEARS];
    lgTyreElement tyre_elements[LG_MAX_GEARS];
    lgActuatorElement actuator_elements[LG_MAX_GEARS];
    lgLockElement lock_elements[LG_MAX_GEARS];
    lgAirframeLoads airframe_loads;
    lgBrakeSystem brakes;
    lgSteeringElement steering_elements[LG_MAX_GEARS];
    lgBendingElement bending_elements[LG_MAX_GEARS];
    lgSwivelElement swivel_elements[LG_MAX_GEARS];
    lgBendingElement stop_elements[LG_MAX_GEARS]; /* single-bar gears' deployed stops (no state) */
    lgGyroscopicElement gyroscopic_elements[LG_MAX_GEARS]; /* the wheels' gyroscopic torque, explicit */
    lgHookElement hook;
    lgStaticReactionElement static_elements[LG_MAX_GEARS];
    lgElement unsprung_elements[LG_MAX_GEARS];
    /* the deck's motion and what stands on it */
    lgDeckHistory deck_history;
    lgDeckPose deck_pose;
    struct {                   /* the rolling-road rig (rolling_road), once engaged */
        bool on;
        lgVec3 road_velocity_mps; /* the surface's, world: the airframe's ground velocity when held, reversed */
        double from_s;
        dJointID hold;         /* the airframe to the world */
    } rig;
    int obstacle_count;
    lgObstacle obstacles[LG_MAX_OBSTACLES];
    /* rollout figures */
    lgVec3 initial_position_w;
    double distance_m;          /* ground distance travelled (deck axes, horizontal) */
    double brake_start_s;       /* first time braking with a wheel on the ground, < 0 none yet */
    double brake_start_distance_m;
    double stop_s;              /* first time at rest after touchdown, < 0 none */
    /* surface: plane through origin with upward normal (world z down) */
    lgVec3 surface_up_w;
    double external_force_b[3], external_moment_b[3];
    /* time keeping */
    double t_s;
    lgHostClock host_clock;    /* the embedding host's clock (lg_sim_step) */
    long steps;
    bool finished;
    const char *end_reason;    /* "duration", "belly_strike", "stopped" */
    char belly_point[LG_NAME_MAX];
    int solver_message_count;  /* ODE's messages over the run (all of them) */
    double solver_message_t_s[LG_SOLVER_MESSAGES_MAX];
    char solver_message[LG_SOLVER_MESSAGES_MAX][128]; /* the first few, with their times */
    double belly_strike_s;
    double wall_s;             /* wall time spent stepping */
    /* previous-step velocity for body accelerations */
    lgVec3 prev_vel_w, prev_omega_b, accel_b, omega_dot_b;
    /* the sample record the step fills for a recorder (lg_channels.c) */
    lgSampleFn sample_fn;
    void *sample_user;
    long sample_every_steps[LG_CHANNEL_SETS];
    int channel_count[LG_CHANNEL_SETS];
    struct lgChannelRow *channels[LG_CHANNEL_SETS];
    double *sample_values;     /* room for the larger set */
    lgHostSide host;
    lgSurfaceFn surface_fn;    /* the host's surface under the tyres, NULL: the scenario's deck */
    void *surface_user;
};

/* Builder (lg_build.c) */
#define LG_GEAR_BODY_MAX 6
/* A gear's bodies and their part names ("strut", "extension", ...); returns
 * the count (lg_frames.c). */
/* The gyroscopic torque -w x (I w) on a body turning at w (world axes,
 * rad/s; N m): what ODE adds when the body's gyroscopic mode is on. */
lgVec3 lg_gyroscopic_torque(dBodyID body, lgVec3 w);
/* Add to the body the gyroscopic torque at the coming step's middle (w
 * extrapolated from the step before, kept in ge): the wheel_gyroscopic
 * element's step. */
void lg_gyroscopic_add(lgGyroscopicElement *ge, dBodyID body);
/* The rolling-road rig: at rolling_road.from_s, hold the airframe and start
 * the road (lg_rig.c); the deck stage adds the road's run. */
void lg_rig_update(lgSim *sim);
/* The oleo's stroke from the geometry: the axle's travel into the strut (m). */
double lg_gear_stroke_m(const lgGear *gear);
int lg_gear_bodies(const lgGear *gear, dBodyID bodies[LG_GEAR_BODY_MAX], const char *names[LG_GEAR_BODY_MAX]);
/* The gear's inertia about its strut joint, every body as a point mass (a
 * lower bound), the unsprung ones closer_m nearer the joint than they are
 * (the oleo's stroke: the smallest it gets) (lg_frames.c). */
double lg_gear_inertia_about_hinge_kgm2(const lgGear *gear, double closer_m);
int lg_build_world(lgSim *sim, lgError *err);
/* The knee stop of a four-bar gear: one-sided, or locked both ways. */
void lg_knee_set_stop(lgSim *sim, lgGear *gear, bool locked);
void lg_destroy_world(lgSim *sim);

/* The initial velocities (rigid motion of every body with the airframe). */
void lg_set_initial_velocities(lgSim *sim);

/* Settling (lg_settle.c): the mechanism's static equilibrium before t = 0. */
int lg_settle(lgSim *sim, lgError *err);

/* Elements (lg_elements.c) */
void lg_elements_register(lgSim *sim);
/* The swivel (lg_swivel_sim.c): true when a gear's swivel has a torque
 * link or an orifice damper (a steered gear is then held through its link,
 * not by its motor); adds gear i's swivel element when it has; the swivel's
 * inertia about its axis (fork and wheel); the initial swivel kick. */
bool lg_swivel_compliant(const lgSteeringDef *st);
void lg_swivel_register(lgSim *sim, int gear_index);
double lg_swivel_inertia_kgm2(const lgGearDef *g);
double lg_swivel_damper_fmax_nm(const lgSteeringDef *st); /* the linear damper motor's finite torque limit */
void lg_swivel_kick(lgSim *sim);
/* Turn a gear's fork and wheel by angle_rad about its swivel axis (+ wheel right). */
void lg_swivel_turn(lgGear *g, double angle_rad);
/* The step's commit stage: every element's commit (after the integration). */
void lg_elements_commit(lgSim *sim);
/* Commands (lg_commands.c): a steered gear's commanded swivel angle now (deg, within its limit): a
 * runtime command (lg_sim_command, the scenario's commands) once one has set
 * it, else the scenario's steering schedule. */
double lg_steering_command_deg(const lgSim *sim, const lgGear *g);
/* Commands (lg_commands.c): the channels' starting state; the forces
 * stage's take of the scenario's due commands and the host's queue; one
 * gear's valve and lock command. */
void lg_commands_init(lgSim *sim);
void lg_commands_take(lgSim *sim);
void lg_command_gear(lgSim *sim, lgGear *g, lgGearCommandKind k);
/* Within this of its deployed angle the knee counts as in the locked position. */
#define LG_LOCK_ENGAGE_DEG 0.25
/* Within this of the stowed angle a retracted gear counts as stowed, and of
 * deployed an extended one as deployed again. */
#define LG_STOWED_TOLERANCE_DEG 0.5

/* Gear walk meters (lg_oscillation.h): the running mean's time constant, the first part of the braked time
 * that only feeds it, the zero-crossing hysteresis of the fore-aft load and of the brake pressure (as a
 * fraction of its maximum). */
#define LG_WALK_TAU_S 0.2
#define LG_WALK_SETTLE_S 0.6
#define LG_WALK_HYSTERESIS_N 500.0
#define LG_WALK_PRESSURE_HYSTERESIS 0.01
#define LG_WALK_LEG_HYSTERESIS_M 1e-4 /* the leg's fore-aft motion at the axle: 0.1 mm */

/* Slip-band half width around braking.target_slip for the summary's in-band time. */
#define LG_SLIP_BAND_HALF_WIDTH 0.08

/* Quasi-static cases (lg_static.c). lg_static_register adds gear i's
 * prescribed reaction (and unsprung load factor) elements and returns true
 * in a static case (the tyre element is then not registered); the world's
 * gravity of a static case from the build pose's rotation; the fixture after
 * settling; its reaction after each step. */
bool lg_static_register(lgSim *sim, int gear_index);
lgVec3 lg_static_gravity_w(const lgScenarioDef *sc, const double body_to_world[9]);
void lg_static_fix(lgSim *sim);
void lg_static_reactions_update(lgSim *sim);

/* Deck (lg_deck.c): move the kinematic deck body to its pose at t. */
void lg_deck_update(lgSim *sim, double t_s);

/* Sensors and results (lg_sensors.c): the stages measure, reactions,
 * results and guards of the step. */
void lg_sensors_update(lgSim *sim);
void lg_reactions_update(lgSim *sim);
void lg_results_update(lgSim *sim);
int lg_check_valid_range(lgSim *sim, lgError *err);

/* Host (lg_host.c): the host's kinematics and the gear's loads on the
 * airframe around dWorldStep; the frame's sums cleared; the host's surface
 * under a tyre (false: none there, or a bad sample, kept in host.surface_error). */
void lg_host_attach_feedback(lgSim *sim); /* once, after the build: feedback on every gear attachment */
void lg_host_before_step(lgSim *sim);
void lg_host_after_step(lgSim *sim);
void lg_host_reset_reactions(lgSim *sim);
bool lg_host_surface_at(lgSim *sim, int gear_index, lgVec3 centre_w, lgVec3 *point_w, lgVec3 *up_w, double *friction,
                        lgVec3 *velocity_w);
/* The step pipeline (lg_step.c): one gear step of dt_s. */
int lg_step_once(lgSim *sim, lgError *err);
/* The stages that make the state at t consistent (deck, measure, forces). */
void lg_step_prepare(lgSim *sim);

/* Channels (lg_channels.c): build the tables for this model, fill a set. */
int lg_channels_init(lgSim *sim);
void lg_channels_free(lgSim *sim);
void lg_channels_fill(const lgSim *sim, lgChannelSet set, double *values);

/* ODE (lg_ode.c): library set-up and a trapped world step. */
void lg_ode_acquire(void);
void lg_ode_release(void);
void lg_ode_keep_abandoned(dThreadingImplementationID impl);
/* Calls fn(arg) (its result in *result) with ODE's failures trapped:
 * returns -1 and ODE's message if ODE failed inside, else 0. */
int lg_ode_call(int (*fn)(void *), void *arg, int *result, char *msg, size_t msg_size);
/* dWorldStep; on an ODE failure returns -1 with ODE's message in msg. */
int lg_ode_step(dWorldID world, double dt_s, char *msg, size_t msg_size);
/* How many messages ODE gave since the last call, the first of them into
 * first (size bytes); the count restarts at 0. */
int lg_ode_take_messages(char *first, size_t size);

/* Frames (lg_frames.c): body-axis <-> world conversions and body lists. */
lgVec3 lg_body_to_world_dir(dBodyID body, lgVec3 v);
lgVec3 lg_body_point_world(dBodyID body, lgVec3 p);
lgVec3 lg_world_to_body_dir(dBodyID body, lgVec3 v);
lgVec3 lg_point_velocity(dBodyID body, lgVec3 p_world);
lgVec3 lg_v3_ode(const dReal *v);
/* Deck-axes position of a world point. */
lgVec3 lg_world_to_deck_point(const lgSim *sim, lgVec3 p_world);
/* The airframe's body-axes points (about the model's reference point, the
 * vehicle CG) in world axes; the reference point and its velocity. */
lgVec3 lg_airframe_point_world(const lgSim *sim, lgVec3 p_b);
lgVec3 lg_airframe_origin_world(const lgSim *sim);
lgVec3 lg_airframe_origin_velocity(const lgSim *sim);
/* Euler 3-2-1 angles (rad) of a body. */
void lg_body_euler(dBodyID body, double *roll, double *pitch, double *yaw);

#endif
