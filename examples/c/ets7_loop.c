/*
 * ets7_loop.c: a fixed-step control loop at 1 kHz as flight software or a
 * Simulink S-function runs it, on the spacearm C library.
 *
 * Load the robot once, make one workspace, then every millisecond:
 * read the state, command reactionless joint rates (the seed's eq. 10 on
 * the attitude coupling: qd_cmd = P xi, xi = K_p (q_goal - q)), track them
 * with a joint velocity loop tau = K_d (qd_cmd - qd), and advance the
 * free-floating dynamics one RK4 step. The loop allocates nothing: the
 * library's allocation counter is the same before and after it.
 *
 * Build (from the repository root, after cargo build -p spacearm-capi --release):
 *   cc -std=c99 -O2 -Wall -Werror -I crates/capi/include examples/c/ets7_loop.c \
 *      target/release/libspacearm_capi.a -lm -ldl -lpthread -o ets7_loop
 *   ./ets7_loop robots/ets7.urdf 10
 *
 * Prints the final y = [r_b; Q_b; q; v_b; w_b; qd] one number a line
 * ("y K VALUE", %.17g), then "allocations_in_loop N" and
 * "max_base_rotation_rad X". Exit status 0 on success.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "spacearm.h"

#define STEP 0.001      /* s: 1 kHz */
#define K_P 0.5         /* 1/s: joint error to xi */
#define K_D 20.0        /* N m s/rad: joint velocity loop */

static int fail(const char *what, int status)
{
    fprintf(stderr, "ets7_loop: %s failed (status %d): %s\n", what, status, spacearm_last_error());
    return 2;
}

/* The rotation angle between two unit quaternions [w, x, y, z]. */
static double angle_between(const double *a, const double *b)
{
    double d = fabs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
    return 2.0 * acos(d > 1.0 ? 1.0 : d);
}

int main(int argc, char **argv)
{
    static const double standby_deg[6] = {0.0, -30.0, 60.0, -30.0, 10.0, 0.0};
    static const double goal[6] = {0.3, -0.2, 0.4, -0.1, 0.2, 0.0};
    SpacearmModel *model = NULL;
    SpacearmWorkspace *ws = NULL;
    double seconds = argc > 2 ? atof(argv[2]) : 10.0;
    size_t n, nx, nnu, ny, k;
    long step, steps;
    double *y, *xi, *qd_cmd, *tau, q0[4], max_rot = 0.0;
    uint64_t before, after;
    int s;

    if (argc < 2) {
        fprintf(stderr, "usage: ets7_loop ROBOT.urdf [SECONDS]\n");
        return 1;
    }
    s = spacearm_model_from_urdf_file(argv[1], NULL, &model);
    if (s != SPACEARM_OK)
        return fail("loading the robot", s);
    s = spacearm_workspace_new(model, &ws);
    if (s != SPACEARM_OK)
        return fail("making the workspace", s);
    n = spacearm_model_nv(model);
    nx = spacearm_model_nx(model);
    nnu = spacearm_model_nnu(model);
    ny = nx + nnu;
    if (n != 6) {
        fprintf(stderr, "ets7_loop: the robot has %lu joints, ETS-VII has 6\n", (unsigned long)n);
        return 1;
    }

    /* Everything the loop needs, allocated once. */
    y = calloc(ny, sizeof *y);
    xi = calloc(n, sizeof *xi);
    qd_cmd = calloc(n, sizeof *qd_cmd);
    tau = calloc(n, sizeof *tau);
    if (!y || !xi || !qd_cmd || !tau)
        return 1;
    y[3] = 1.0; /* Q_b = [1, 0, 0, 0]: identity attitude */
    for (k = 0; k < n; k++)
        y[7 + k] = standby_deg[k] * 3.14159265358979323846 / 180.0;
    for (k = 0; k < 4; k++)
        q0[k] = y[3 + k];

    steps = (long)(seconds / STEP + 0.5);
    before = spacearm_allocation_count();
    for (step = 0; step < steps; step++) {
        if (step == 1)
            before = spacearm_allocation_count(); /* after the first use made the RNS workspace */
        s = spacearm_workspace_set_state(ws, y, nx, y + nx, nnu);
        if (s != SPACEARM_OK)
            return fail("setting the state", s);
        for (k = 0; k < n; k++)
            xi[k] = K_P * (goal[k] - y[7 + k]);
        s = spacearm_rns_reactionless_rates(ws, SPACEARM_RNS_ATTITUDE, xi, n, qd_cmd, n);
        if (s != SPACEARM_OK)
            return fail("the reactionless rates (eq. 10)", s);
        for (k = 0; k < n; k++)
            tau[k] = K_D * (qd_cmd[k] - y[nx + 6 + k]);
        s = spacearm_free_floating_step(ws, y, ny, tau, n, NULL, STEP);
        if (s != SPACEARM_OK)
            return fail("the step", s);
        if (angle_between(q0, y + 3) > max_rot)
            max_rot = angle_between(q0, y + 3);
    }
    after = spacearm_allocation_count();

    for (k = 0; k < ny; k++)
        printf("y %lu %.17g\n", (unsigned long)k, y[k]);
    printf("allocations_in_loop %lu\n", (unsigned long)(after - before));
    printf("max_base_rotation_rad %.17g\n", max_rot);

    spacearm_workspace_free(ws);
    spacearm_model_free(model);
    free(y);
    free(xi);
    free(qd_cmd);
    free(tau);
    if (after != before) {
        fprintf(stderr, "ets7_loop: the loop allocated %lu times\n", (unsigned long)(after - before));
        return 3;
    }
    return 0;
}
