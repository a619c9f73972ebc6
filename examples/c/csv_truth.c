/*
 * csv_truth.c -- drive the drins C API from a CSV of truth samples, as a C
 * tool with its own trajectory would: create the simulator at the first row
 * (drins_sim_new_with_truth), then drins_sim_advance to each following row.
 * At row FIX_ROW a perfect external position fix is applied
 * (drins_sim_apply_fix). Halfway through, the state is saved to a caller
 * buffer; after the last row it is restored and the second half is replayed,
 * and the replay must end bit-identical in every output of the core's table
 * (drins_output_count, drins_sim_get_outputs; a difference names the output).
 *
 * Usage: csv_truth TRUTH.csv [SCENARIO.json [FIX_ROW]]
 *   TRUTH.csv  columns time_s,latitude_deg,longitude_deg,height_m,v_east_mps,
 *              v_north_mps,v_up_mps,roll_deg,pitch_deg,heading_deg (one header line)
 *   FIX_ROW    0-based row index of the fix (default 150; -1 = none)
 *
 * Prints every 10th row: time_s radial_m phi_up_arcmin heading_error_arcmin
 * tracking_error_m, then "replay identical" (exit 0) or "replay DIFFERS" (exit 1).
 */
#include "drins.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_ROWS 100000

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

static int read_csv(const char *path, drins_truth_sample **rows_out, int *n_out) {
    FILE *f = fopen(path, "r");
    char line[1024];
    drins_truth_sample *rows;
    int n = 0;
    if (!f) return 1;
    rows = calloc(MAX_ROWS, sizeof *rows);
    if (!rows || !fgets(line, sizeof line, f)) { /* header */
        free(rows);
        fclose(f);
        return 1;
    }
    while (n < MAX_ROWS && fgets(line, sizeof line, f)) {
        drins_truth_sample *s = &rows[n];
        if (sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &s->time_s, &s->latitude_deg, &s->longitude_deg,
                   &s->height_m, &s->v_east_mps, &s->v_north_mps, &s->v_up_mps, &s->roll_deg, &s->pitch_deg,
                   &s->heading_deg) != 10)
            continue;
        s->has_rates = 0;
        n++;
    }
    fclose(f);
    *rows_out = rows;
    *n_out = n;
    return 0;
}

static int check(drins_sim *sim, drins_status st, const char *what) {
    if (st == DRINS_OK) return 0;
    fprintf(stderr, "%s: status %d: %s\n", what, (int)st, drins_sim_last_error(sim));
    return 1;
}

/* Advances over rows [from, to), printing every 10th row if `print`. */
static int run_rows(drins_sim *sim, const drins_truth_sample *rows, int from, int to, int fix_row, int print) {
    int i;
    for (i = from; i < to; i++) {
        drins_nav nav;
        drins_errors err;
        if (check(sim, drins_sim_advance(sim, &rows[i]), "drins_sim_advance")) return 1;
        if (i == fix_row &&
            check(sim, drins_sim_apply_fix(sim, rows[i].latitude_deg, rows[i].longitude_deg), "drins_sim_apply_fix"))
            return 1;
        if (!print || i % 10 != 0) continue;
        if (check(sim, drins_sim_get_nav(sim, &nav), "drins_sim_get_nav") ||
            check(sim, drins_sim_get_errors(sim, &err), "drins_sim_get_errors"))
            return 1;
        printf("%.17e %.17e %.17e %.17e %.17e\n", nav.time_s, err.radial_m, err.phi_up_arcmin, err.heading_arcmin,
               nav.truth_tracking_error_m);
    }
    return 0;
}

/* Every output of the core's table (drins_output_count values), into a new array. */
static double *get_outputs(drins_sim *sim) {
    size_t n = drins_output_count();
    double *v = malloc(n * sizeof *v);
    if (v && check(sim, drins_sim_get_outputs(sim, v, n), "drins_sim_get_outputs")) {
        free(v);
        v = NULL;
    }
    return v;
}

/* The first output that differs (bit for bit), or -1. */
static long first_difference(const double *a, const double *b) {
    for (size_t i = 0; i < drins_output_count(); i++)
        if (memcmp(&a[i], &b[i], sizeof a[i]) != 0) return (long)i;
    return -1;
}

int main(int argc, char **argv) {
    drins_truth_sample *rows = NULL;
    int n = 0, mid, fix_row = 150, rc = 1;
    char *json = NULL;
    drins_sim *sim = NULL;
    unsigned char *state = NULL;
    size_t state_len = 0, written = 0;
    double *end1 = NULL, *end2 = NULL;
    long diff;

    if (argc < 2 || argc > 4) {
        fprintf(stderr, "usage: %s TRUTH.csv [SCENARIO.json [FIX_ROW]]\n", argv[0]);
        return 2;
    }
    if (read_csv(argv[1], &rows, &n) || n < 2) {
        fprintf(stderr, "cannot read at least two rows from %s\n", argv[1]);
        free(rows);
        return 2;
    }
    if (argc >= 3 && !(json = read_file(argv[2]))) {
        fprintf(stderr, "cannot read %s\n", argv[2]);
        free(rows);
        return 2;
    }
    if (argc == 4) fix_row = atoi(argv[3]);

    if (drins_sim_new_with_truth(json, &rows[0], &sim) != DRINS_OK) {
        fprintf(stderr, "drins_sim_new_with_truth: %s\n", drins_sim_last_error(NULL));
        goto done;
    }
    mid = n / 2;
    if (run_rows(sim, rows, 1, mid, fix_row, 1)) goto done;

    /* Save: query the size, then write. */
    if (drins_sim_save_state(sim, NULL, 0, &state_len) != DRINS_BUFFER_TOO_SMALL) {
        fprintf(stderr, "size query did not report DRINS_BUFFER_TOO_SMALL\n");
        goto done;
    }
    state = malloc(state_len);
    if (!state || check(sim, drins_sim_save_state(sim, state, state_len, &written), "drins_sim_save_state")) goto done;

    if (run_rows(sim, rows, mid, n, fix_row, 1)) goto done;
    if (!(end1 = get_outputs(sim))) goto done;

    /* Restore and replay the second half. */
    if (check(sim, drins_sim_restore_state(sim, state, written), "drins_sim_restore_state")) goto done;
    if (run_rows(sim, rows, mid, n, fix_row, 0)) goto done;
    if (!(end2 = get_outputs(sim))) goto done;
    diff = first_difference(end1, end2);
    if (diff < 0) {
        printf("replay identical (%lu state bytes, %lu outputs)\n", (unsigned long)written,
               (unsigned long)drins_output_count());
        rc = 0;
    } else {
        printf("replay DIFFERS in %s [%s]: %.17g vs %.17g\n", drins_output_name((size_t)diff),
               drins_output_unit((size_t)diff), end1[diff], end2[diff]);
    }
done:
    drins_sim_free(sim);
    free(end1);
    free(end2);
    free(state);
    free(json);
    free(rows);
    return rc;
}
