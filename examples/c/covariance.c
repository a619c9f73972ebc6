/*
 * covariance.c -- "what sigma will this INS give", without a Monte Carlo:
 * the covariance analysis of a scenario through the drins C API
 * (drins_covariance), here the stationary TPR scenario of Zheng et al. 2015
 * §4.3 for the conventional reset and TPR.
 *
 * Usage: covariance SCENARIO.json [METHODS]
 *   SCENARIO.json  e.g. stationary_tpr.json (the JSON of the simulation example)
 *   METHODS        comma-separated reset methods (default "conventional,tpr")
 *
 * Prints the model's notes as "#" lines, then one line per method and row:
 *   method_index time_h sigma_phi_up_arcmin sigma_north_m sigma_east_m rms_radial_m
 * with %.17e so that the numbers round-trip exactly ("nan" where the model
 * does not follow the simulator).
 */
#include "drins.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

int main(int argc, char **argv) {
    const char *methods = argc > 2 ? argv[2] : "conventional,tpr";
    drins_cov_result *cov = NULL;
    size_t n_methods = 0, n_rows = 0, m, r;
    const char *notes, *line;
    char *json;
    int rc = 0;

    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: %s SCENARIO.json [METHODS]\n", argv[0]);
        return 2;
    }
    json = read_file(argv[1]);
    if (!json) {
        fprintf(stderr, "cannot read %s\n", argv[1]);
        return 1;
    }
    if (drins_covariance(json, methods, &cov) != DRINS_OK) {
        fprintf(stderr, "drins_covariance: %s\n", drins_sim_last_error(NULL));
        free(json);
        return 1;
    }
    free(json);
    /* The notes, one "#" line each. */
    notes = drins_covariance_notes(cov);
    for (line = notes; *line;) {
        const char *end = strchr(line, '\n');
        int len = end ? (int)(end - line) : (int)strlen(line);
        printf("# %.*s\n", len, line);
        line += len + (end ? 1 : 0);
    }
    if (drins_covariance_size(cov, &n_methods, &n_rows) != DRINS_OK) {
        fprintf(stderr, "drins_covariance_size: %s\n", drins_sim_last_error(NULL));
        drins_covariance_free(cov);
        return 1;
    }
    for (m = 0; m < n_methods; m++) {
        printf("# method %u: %s\n", (unsigned)m, drins_covariance_method(cov, m));
        for (r = 0; r < n_rows; r++) {
            drins_cov_row row;
            if (drins_covariance_row(cov, m, r, &row) != DRINS_OK) {
                fprintf(stderr, "drins_covariance_row: %s\n", drins_sim_last_error(NULL));
                rc = 1;
                break;
            }
            printf("%u %.17e %.17e %.17e %.17e %.17e\n", (unsigned)m, row.time_h,
                   row.sigma_phi_up_arcmin, row.sigma_north_m, row.sigma_east_m, row.rms_radial_m);
        }
    }
    drins_covariance_free(cov);
    return rc;
}
