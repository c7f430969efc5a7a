/* lg_model.c - default initialisers for the definition structs.
 *
 * The config loader applies the same defaults for optional keys; a test
 * (tests/test_config.c) checks that a file giving only required keys yields
 * these values, so the two cannot drift apart silently. */
#include "lg_model.h"

#include <string.h>

void lg_default_oleo(lgOleoDef *oleo)
{
    memset(oleo, 0, sizeof *oleo);
    oleo->law = lg_oleo_linear;
    oleo->polytropic_index = 1.3;
    oleo->ck = 1.0;
    oleo->seal_friction_n = 0.0;
    oleo->friction_velocity_mps = 0.01;
    oleo->stop_stiffness_npm = 5e7;
    oleo->stop_damping_nspm = 2e4;
}

void lg_default_tyre(lgTyreDef *tyre)
{
    memset(tyre, 0, sizeof *tyre);
    tyre->vertical = lg_tyre_linear;
    tyre->curve_b = 10.0;
    tyre->curve_c = 1.9;
    tyre->curve_e = 0.97;
    tyre->cornering_per_rad = 8.0;
    tyre->rolling_resistance = 0.02;
    tyre->low_speed_mps = 0.5;
    tyre->lateral_stiffness_npm = 5.0e5;
}

void lg_default_gear(lgGearDef *gear)
{
    memset(gear, 0, sizeof *gear);
    gear->type = lg_gear_single_bar;
    gear->knee_toward_strut_hinge = true;
    gear->actuator_attach = lg_attach_strut;
    gear->deployed_stop_stiffness_nmprad = 1.0e7;
    gear->deployed_stop_damping_nmsprad = 2.0e5;
    lg_default_oleo(&gear->oleo);
    lg_default_tyre(&gear->tyre);
}

void lg_default_model(lgModelDef *model)
{
    memset(model, 0, sizeof *model);
    for (int i = 0; i < LG_MAX_GEARS; i++)
        lg_default_gear(&model->gears[i]);
}

void lg_default_scenario(lgScenarioDef *scenario)
{
    memset(scenario, 0, sizeof *scenario);
    lg_default_model(&scenario->model);
    scenario->output_interval_s = 0.0; /* 0 = every step (dt_s) */
    scenario->stop_on_collapse = true;
    scenario->environment.gravity_mps2 = 9.80665;
    scenario->environment.air_density_kgpm3 = 1.225;
    scenario->environment.lift_fraction = 1.0;
}

double lg_link_mass_kg(const lgLinkDef *link)
{
    return link->density_kgpm3 * link->section_m2 * link->length_m;
}
