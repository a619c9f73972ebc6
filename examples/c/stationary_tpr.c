/*
 * stationary_tpr.c -- the stationary TPR scenario of Zheng et al. 2015 §4.3
 * through the drins C API, with no truth of its own: the scenario's truth
 * source (stationary at Wuhan) drives the simulator via drins_sim_step_source.
 *
 * Usage: stationary_tpr SCENARIO.json [HOURS]
 *   SCENARIO.json  e.g. stationary_tpr.json (the JSON the Rust-side test uses)
 *   HOURS          run length in hours (default 72; may be fractional)
 *
 * Prints one line per hour (and at the end if HOURS is not whole):
 *   time_h radial_m phi_up_arcmin reset_count
 * with %.17e so that the numbers round-trip exactly.
 */
#include "drins.h"

#include <stdio.h>
#include <stdlib.h>

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    char *buf;
    long n;
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return NULL;
    }
    buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    if (buf) buf[n] = '\0';
    fclose(f);
    return buf;
}

static int print_row(drins_sim *sim) {
    drins_nav nav;
    drins_errors err;
    if (drins_sim_get_nav(sim, &nav) != DRINS_OK || drins_sim_get_errors(sim, &err) != DRINS_OK) {
        fprintf(stderr, "read failed: %s\n", drins_sim_last_error(sim));
        return 1;
    }
    printf("%.17e %.17e %.17e %u\n", nav.time_s / 3600.0, err.radial_m, err.phi_up_arcmin, nav.reset_count);
    return 0;
}

int main(int argc, char **argv) {
    char *json;
    double hours = 72.0, done_s = 0.0, total_s;
    drins_sim *sim = NULL;
    drins_status st;
    int rc = 0;

    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: %s SCENARIO.json [HOURS]\n", argv[0]);
        return 2;
    }
    if (argc == 3) hours = atof(argv[2]);
    if (!(hours > 0.0)) {
        fprintf(stderr, "HOURS must be positive\n");
        return 2;
    }
    json = read_file(argv[1]);
    if (!json) {
        fprintf(stderr, "cannot read %s\n", argv[1]);
        return 2;
    }
    st = drins_sim_new(json, &sim);
    free(json);
    if (st != DRINS_OK) {
        fprintf(stderr, "drins_sim_new: status %d: %s\n", (int)st, drins_sim_last_error(NULL));
        return 1;
    }
    printf("# drins %s: time_h radial_m phi_up_arcmin reset_count\n", drins_version_string());
    total_s = hours * 3600.0;
    rc = print_row(sim);
    while (rc == 0 && done_s < total_s) {
        double step = total_s - done_s < 3600.0 ? total_s - done_s : 3600.0;
        st = drins_sim_step_source(sim, step);
        if (st != DRINS_OK) {
            fprintf(stderr, "drins_sim_step_source: status %d: %s\n", (int)st, drins_sim_last_error(sim));
            rc = 1;
            break;
        }
        done_s += step;
        rc = print_row(sim);
    }
    drins_sim_free(sim);
    return rc;
}
