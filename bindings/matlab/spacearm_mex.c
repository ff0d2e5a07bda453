/*
 * spacearm_mex.c: the one MEX gateway of the MATLAB/Octave package, over
 * the spacearm C library (crates/capi/include/spacearm.h). The same source
 * builds with `mkoctfile --mex` in Octave (bash bindings/matlab/build.sh)
 * and with `mex` in MATLAB (untested here; README).
 *
 * Called as spacearm_mex(COMMAND, ...) by +spacearm/Model.m and, for the
 * commands `sd_*` (spacedyn_mex.c, included below), by the SpaceDyn-
 * compatible functions in spacedyn/; never by users.
 * A model is an integer handle into the table below, each with its own
 * workspace (MEX functions run on MATLAB's one interpreter thread). Every
 * library error becomes an error `spacearm:error` with the library's
 * one-line message.
 */
#include <string.h>

#include "mex.h"
#include "spacearm.h"

#define MAX_MODELS 1024

typedef struct {
    SpacearmModel *model;
    SpacearmWorkspace *ws;
    SpacearmFlexibleBase *flex; /* set by 'flex' (NULL until then) */
} Slot;

static Slot slots[MAX_MODELS];
static int exit_registered = 0;
static void lp_free_all(void); /* spacedyn_mex.c */

static void free_all(void)
{
    int k;
    lp_free_all();
    for (k = 0; k < MAX_MODELS; k++) {
        spacearm_flexible_base_free(slots[k].flex);
        slots[k].flex = NULL;
        spacearm_workspace_free(slots[k].ws);
        spacearm_model_free(slots[k].model);
        slots[k].ws = NULL;
        slots[k].model = NULL;
    }
}

static void check(int status)
{
    if (status != SPACEARM_OK)
        mexErrMsgIdAndTxt("spacearm:error", "%s", spacearm_last_error());
}

static void need(int nrhs, int count, const char *usage)
{
    if (nrhs < count)
        mexErrMsgIdAndTxt("spacearm:usage", "spacearm_mex: usage: %s", usage);
}

/* A real double array argument (any shape), and its element count. */
static const double *doubles(const mxArray *a, const char *name, size_t *len)
{
    if (!mxIsDouble(a) || mxIsComplex(a) || mxIsSparse(a))
        mexErrMsgIdAndTxt("spacearm:argument", "`%s` must be a real double array", name);
    *len = mxGetNumberOfElements(a);
    return *len ? mxGetPr(a) : NULL;
}

/* A real scalar. */
static double scalar(const mxArray *a, const char *name)
{
    size_t len;
    const double *p = doubles(a, name, &len);
    if (len != 1)
        mexErrMsgIdAndTxt("spacearm:argument", "`%s` must be a scalar", name);
    return p[0];
}

/* A string argument (free with mxFree). */
static char *text(const mxArray *a, const char *name)
{
    char *s;
    if (!mxIsChar(a))
        mexErrMsgIdAndTxt("spacearm:argument", "`%s` must be a string", name);
    s = mxArrayToString(a);
    if (!s)
        mexErrMsgIdAndTxt("spacearm:argument", "`%s` cannot be read as text", name);
    return s;
}

static Slot *slot_of(const mxArray *a)
{
    double h = scalar(a, "handle");
    int k = (int)h - 1;
    if ((double)(k + 1) != h || k < 0 || k >= MAX_MODELS || !slots[k].model)
        mexErrMsgIdAndTxt("spacearm:argument", "not a live spacearm model handle");
    return &slots[k];
}

static mxArray *matrix(size_t rows, size_t cols, double **data)
{
    mxArray *m = mxCreateDoubleMatrix(rows, cols, mxREAL);
    *data = mxGetPr(m);
    return m;
}

static mxArray *names(const char *(*get)(const SpacearmModel *, size_t), const SpacearmModel *m, size_t count)
{
    mxArray *c = mxCreateCellMatrix(count, 1);
    size_t k;
    for (k = 0; k < count; k++)
        mxSetCell(c, k, mxCreateString(get(m, k)));
    return c;
}

/* load: spacearm_mex('load', TEXT, IS_STRING, STRICT, REPAIR, BASE_FRAME, BASE_BODY, ROOT) */
static void load(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    SpacearmOptions *opts = NULL;
    SpacearmModel *model = NULL;
    SpacearmWorkspace *ws = NULL;
    char *src, *frame, *root;
    size_t blen;
    const double *body;
    int k, status;
    (void)nlhs;
    need(nrhs, 8, "spacearm_mex('load', text, is_string, strict, repair, base_frame, base_body, root)");
    for (k = 0; k < MAX_MODELS && slots[k].model; k++)
        ;
    if (k == MAX_MODELS)
        mexErrMsgIdAndTxt("spacearm:error", "too many models loaded (%d): delete some", MAX_MODELS);
    check(spacearm_options_new(&opts));
    status = spacearm_options_set_strict(opts, scalar(prhs[3], "strict") != 0);
    if (status == SPACEARM_OK)
        status = spacearm_options_set_repair(opts, scalar(prhs[4], "repair") != 0);
    frame = text(prhs[5], "base_frame");
    if (status == SPACEARM_OK && frame[0])
        status = spacearm_options_set_base_frame(opts, frame);
    mxFree(frame);
    root = text(prhs[7], "root");
    if (status == SPACEARM_OK && root[0])
        status = spacearm_options_set_root(opts, root);
    mxFree(root);
    body = doubles(prhs[6], "base_body", &blen);
    if (status == SPACEARM_OK && blen) {
        if (blen != 1 && blen != 4 && blen != 13) {
            spacearm_options_free(opts);
            mexErrMsgIdAndTxt("spacearm:argument",
                              "`base_body` is [mass], [mass, com(3)] or [mass, com(3), inertia(9, column-major)]");
        }
        status = spacearm_options_set_base_body(opts, body[0], blen >= 4 ? body + 1 : NULL,
                                                blen == 13 ? body + 4 : NULL);
    }
    if (status != SPACEARM_OK) {
        spacearm_options_free(opts);
        check(status);
    }
    src = text(prhs[1], "urdf");
    if (scalar(prhs[2], "is_string") != 0)
        status = spacearm_model_from_urdf_string(src, opts, &model);
    else
        status = spacearm_model_from_urdf_file(src, opts, &model);
    mxFree(src);
    spacearm_options_free(opts);
    check(status);
    status = spacearm_workspace_new(model, &ws);
    if (status != SPACEARM_OK) {
        spacearm_model_free(model);
        check(status);
    }
    slots[k].model = model;
    slots[k].ws = ws;
    if (!exit_registered) {
        mexAtExit(free_all);
        exit_registered = 1;
    }
    plhs[0] = mxCreateDoubleScalar(k + 1);
}

/* Sets the workspace's state from prhs[2] (x) and prhs[3] (nu). */
static void set_state(Slot *s, int nrhs, const mxArray *prhs[])
{
    size_t xl, nl;
    const double *x, *nu;
    need(nrhs, 4, "spacearm_mex(command, handle, x, nu, ...)");
    x = doubles(prhs[2], "x", &xl);
    nu = doubles(prhs[3], "nu", &nl);
    check(spacearm_workspace_set_state(s->ws, x, xl, nu, nl));
}

static int frame_arg(const mxArray *a)
{
    return (int)scalar(a, "frame");
}

#include "spacedyn_mex.c"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    char *cmd;
    Slot *s;
    size_t n, nnu, len, len2;
    double *o, *o2;
    const double *a, *b;

    need(nrhs, 1, "spacearm_mex(command, ...)");
    cmd = text(prhs[0], "command");
    if (!strcmp(cmd, "load")) {
        mxFree(cmd);
        load(nlhs, plhs, nrhs, prhs);
        return;
    }
    if (!strncmp(cmd, "sd_", 3)) {
        spacedyn_command(cmd, nlhs, plhs, nrhs, prhs);
        mxFree(cmd);
        return;
    }
    if (!strcmp(cmd, "derivative_keys")) { /* no model needed */
        size_t count = 0, k;
        while (spacearm_derivative_key(count))
            count++;
        plhs[0] = mxCreateCellMatrix(count, 1);
        for (k = 0; k < count; k++)
            mxSetCell(plhs[0], k, mxCreateString(spacearm_derivative_key(k)));
        mxFree(cmd);
        return;
    }
    need(nrhs, 2, "spacearm_mex(command, handle, ...)");
    s = slot_of(prhs[1]);
    n = spacearm_model_nv(s->model);
    nnu = spacearm_model_nnu(s->model);

    if (!strcmp(cmd, "free")) {
        spacearm_flexible_base_free(s->flex);
        s->flex = NULL;
        spacearm_workspace_free(s->ws);
        spacearm_model_free(s->model);
        s->ws = NULL;
        s->model = NULL;
    } else if (!strcmp(cmd, "sizes")) {
        plhs[0] = matrix(1, 6, &o);
        o[0] = (double)spacearm_model_nq(s->model);
        o[1] = (double)spacearm_model_nv(s->model);
        o[2] = (double)spacearm_model_nbase(s->model);
        o[3] = (double)spacearm_model_nx(s->model);
        o[4] = (double)nnu;
        o[5] = (double)spacearm_model_nframes(s->model);
    } else if (!strcmp(cmd, "mass")) {
        plhs[0] = mxCreateDoubleScalar(spacearm_model_total_mass(s->model));
    } else if (!strcmp(cmd, "joint_names")) {
        plhs[0] = names(spacearm_model_joint_name, s->model, n);
    } else if (!strcmp(cmd, "q_names")) {
        plhs[0] = names(spacearm_model_q_name, s->model, spacearm_model_nq(s->model));
    } else if (!strcmp(cmd, "v_names")) {
        plhs[0] = names(spacearm_model_v_name, s->model, n);
    } else if (!strcmp(cmd, "base_names")) {
        plhs[0] = names(spacearm_model_base_name, s->model, spacearm_model_nbase(s->model));
    } else if (!strcmp(cmd, "root")) {
        plhs[0] = mxCreateString(spacearm_model_root(s->model));
    } else if (!strcmp(cmd, "frame_names")) {
        plhs[0] = names(spacearm_model_frame_name, s->model, spacearm_model_nframes(s->model));
    } else if (!strcmp(cmd, "warnings")) {
        plhs[0] = names(spacearm_model_warning, s->model, spacearm_model_warning_count(s->model));
    } else if (!strcmp(cmd, "frame")) {
        int id, status;
        char *name;
        need(nrhs, 3, "spacearm_mex('frame', handle, name)");
        name = text(prhs[2], "name");
        status = spacearm_model_frame_id(s->model, name, &id);
        mxFree(name);
        check(status);
        plhs[0] = mxCreateDoubleScalar(id);
    } else if (!strcmp(cmd, "structure")) {
        /* [parent, kind, T (3 x nb), R (3 x 3nb), mass, com (3 x nb), I (3 x 3nb)] of the bodies, then
           [body, T (3 x nf), R (3 x 3nf), massless_end] of the frames */
        size_t nb = spacearm_model_nbodies(s->model), nf = spacearm_model_nframes(s->model), k;
        double *par, *kind, *t, *r, *mass, *com, *in, *fb, *ft, *fr, *fe;
        plhs[0] = matrix(1, nb, &par);
        plhs[1] = matrix(1, nb, &kind);
        plhs[2] = matrix(3, nb, &t);
        plhs[3] = matrix(3, 3 * nb, &r);
        plhs[4] = matrix(1, nb, &mass);
        plhs[5] = matrix(3, nb, &com);
        plhs[6] = matrix(3, 3 * nb, &in);
        plhs[7] = matrix(1, nf, &fb);
        plhs[8] = matrix(3, nf, &ft);
        plhs[9] = matrix(3, 3 * nf, &fr);
        plhs[10] = matrix(1, nf, &fe);
        for (k = 0; k < nb; k++) {
            int p, kd;
            check(spacearm_model_body(s->model, k, &p, &kd, t + 3 * k, 3, r + 9 * k, 9, mass + k, com + 3 * k, 3,
                                      in + 9 * k, 9));
            par[k] = p;
            kind[k] = kd;
        }
        for (k = 0; k < nf; k++) {
            int b, end;
            check(spacearm_model_frame_placement(s->model, (int)k, &b, ft + 3 * k, 3, fr + 9 * k, 9, &end));
            fb[k] = b;
            fe[k] = end;
        }
    } else if (!strcmp(cmd, "gravity")) {
        need(nrhs, 3, "spacearm_mex('gravity', handle, g)");
        a = doubles(prhs[2], "gravity", &len);
        if (len != 3)
            mexErrMsgIdAndTxt("spacearm:argument", "`gravity` must have 3 entries");
        check(spacearm_workspace_set_gravity(s->ws, a));
    } else if (!strcmp(cmd, "wrenches")) {
        int ids[64];
        size_t k;
        need(nrhs, 4, "spacearm_mex('wrenches', handle, frames, W)");
        a = doubles(prhs[2], "frames", &len);
        b = doubles(prhs[3], "W", &len2);
        if (len > 64)
            mexErrMsgIdAndTxt("spacearm:argument", "at most 64 wrenches");
        for (k = 0; k < len; k++)
            ids[k] = (int)a[k];
        check(spacearm_workspace_set_wrenches(s->ws, ids, len, b, len2));
    } else if (!strcmp(cmd, "com")) {
        set_state(s, nrhs, prhs);
        plhs[0] = matrix(3, 1, &o);
        check(spacearm_center_of_mass(s->ws, o, 3));
    } else if (!strcmp(cmd, "crba")) {
        set_state(s, nrhs, prhs);
        plhs[0] = matrix(nnu, nnu, &o);
        check(spacearm_crba(s->ws, o, nnu * nnu));
    } else if (!strcmp(cmd, "c")) {
        set_state(s, nrhs, prhs);
        plhs[0] = matrix(nnu, 1, &o);
        check(spacearm_nonlinear_effects(s->ws, o, nnu));
    } else if (!strcmp(cmd, "rnea")) {
        set_state(s, nrhs, prhs);
        need(nrhs, 5, "spacearm_mex('rnea', handle, x, nu, nu_dot)");
        a = doubles(prhs[4], "nu_dot", &len);
        plhs[0] = matrix(nnu, 1, &o);
        check(spacearm_inverse_dynamics(s->ws, a, len, o, nnu));
    } else if (!strcmp(cmd, "aba")) {
        set_state(s, nrhs, prhs);
        need(nrhs, 6, "spacearm_mex('aba', handle, x, nu, tau, base_wrench)");
        a = doubles(prhs[4], "tau", &len);
        b = doubles(prhs[5], "base_wrench", &len2);
        if (len2 != 0 && len2 != 6)
            mexErrMsgIdAndTxt("spacearm:argument", "`base_wrench` must have 6 entries or be []");
        plhs[0] = matrix(nnu, 1, &o);
        check(spacearm_forward_dynamics(s->ws, a, len, b, o, nnu));
    } else if (!strcmp(cmd, "momentum")) {
        set_state(s, nrhs, prhs);
        need(nrhs, 5, "spacearm_mex('momentum', handle, x, nu, about_com)");
        plhs[0] = matrix(spacearm_model_nbase(s->model), 1, &o);
        check(spacearm_momentum(s->ws, scalar(prhs[4], "about_com") != 0, o, spacearm_model_nbase(s->model)));
    } else if (!strcmp(cmd, "pose")) {
        set_state(s, nrhs, prhs);
        need(nrhs, 5, "spacearm_mex('pose', handle, x, nu, frame)");
        plhs[0] = matrix(3, 1, &o);
        plhs[1] = matrix(3, 3, &o2);
        check(spacearm_frame_pose(s->ws, frame_arg(prhs[4]), o, 3, o2, 9));
    } else if (!strcmp(cmd, "jacobian")) {
        set_state(s, nrhs, prhs);
        need(nrhs, 5, "spacearm_mex('jacobian', handle, x, nu, frame)");
        plhs[0] = matrix(6, spacearm_model_nbase(s->model), &o);
        plhs[1] = matrix(6, n, &o2);
        check(spacearm_frame_jacobian(s->ws, frame_arg(prhs[4]), o, 6 * spacearm_model_nbase(s->model), o2, 6 * n));
    } else if (!strcmp(cmd, "gj")) {
        set_state(s, nrhs, prhs);
        need(nrhs, 5, "spacearm_mex('gj', handle, x, nu, frame)");
        plhs[0] = matrix(6, n, &o);
        check(spacearm_generalized_jacobian(s->ws, frame_arg(prhs[4]), o, 6 * n));
    } else if (!strcmp(cmd, "reactionless")) {
        set_state(s, nrhs, prhs);
        need(nrhs, 6, "spacearm_mex('reactionless', handle, x, nu, kind, xi)");
        a = doubles(prhs[5], "xi", &len);
        plhs[0] = matrix(n, 1, &o);
        check(spacearm_rns_reactionless_rates(s->ws, (int)scalar(prhs[4], "kind"), a, len, o, n));
    } else if (!strcmp(cmd, "projector")) {
        set_state(s, nrhs, prhs);
        need(nrhs, 5, "spacearm_mex('projector', handle, x, nu, kind)");
        plhs[0] = matrix(n, n, &o);
        check(spacearm_rns_projector(s->ws, (int)scalar(prhs[4], "kind"), o, n * n));
    } else if (!strcmp(cmd, "general")) {
        set_state(s, nrhs, prhs);
        need(nrhs, 7, "spacearm_mex('general', handle, x, nu, kind, c_m, xi)");
        a = doubles(prhs[5], "c_m", &len);
        b = doubles(prhs[6], "xi", &len2);
        plhs[0] = matrix(n, 1, &o);
        check(spacearm_rns_general_rates(s->ws, (int)scalar(prhs[4], "kind"), a, len, b, len2, o, n));
    } else if (!strcmp(cmd, "suppression")) {
        const double *c;
        size_t len3;
        set_state(s, nrhs, prhs);
        need(nrhs, 8, "spacearm_mex('suppression', handle, x, nu, kind, G, delta_x_b, xi)");
        a = doubles(prhs[5], "gain", &len);
        b = doubles(prhs[6], "delta_x_b", &len2);
        c = doubles(prhs[7], "xi", &len3);
        plhs[0] = matrix(n, 1, &o);
        check(spacearm_rns_suppression_rates(s->ws, (int)scalar(prhs[4], "kind"), a, len, b, len2,
                                             len3 ? c : NULL, len3, o, n));
    } else if (!strcmp(cmd, "task")) {
        set_state(s, nrhs, prhs);
        need(nrhs, 9, "spacearm_mex('task', handle, x, nu, frame, space, rate, solver, param)");
        a = doubles(prhs[6], "task_rate", &len);
        plhs[0] = matrix(n, 1, &o);
        check(spacearm_rns_task_rates(s->ws, frame_arg(prhs[4]), (int)scalar(prhs[5], "space"), a, len,
                                      (int)scalar(prhs[7], "solver"), scalar(prhs[8], "param"), o, n));
    } else if (!strcmp(cmd, "flex")) {
        SpacearmFlexibleBase *flex = NULL;
        const double *mask_in, *rest, *g;
        int mask[6];
        size_t lk, ld, lm, lr, lg, k;
        need(nrhs, 7, "spacearm_mex('flex', handle, K, D, mask, rest, gravity)");
        a = doubles(prhs[2], "stiffness", &lk);
        b = doubles(prhs[3], "damping", &ld);
        mask_in = doubles(prhs[4], "mask", &lm);
        rest = doubles(prhs[5], "rest", &lr);
        g = doubles(prhs[6], "gravity", &lg);
        if (lk != 36 || ld != 36 || (lm != 0 && lm != 6) || (lr != 0 && lr != 7) || (lg != 0 && lg != 3))
            mexErrMsgIdAndTxt("spacearm:argument",
                              "K and D are 6 x 6, mask 6 flags or [], rest [r; Q] (7) or [], gravity 3 or []");
        for (k = 0; k < 6; k++)
            mask[k] = lm ? mask_in[k] != 0 : 1;
        check(spacearm_flexible_base_new(s->model, a, b, mask, lr ? rest : NULL, lg ? g : NULL, &flex));
        spacearm_flexible_base_free(s->flex);
        s->flex = flex;
    } else if (!strcmp(cmd, "flex_step")) {
        need(nrhs, 5, "spacearm_mex('flex_step', handle, y, tau, h)");
        if (!s->flex)
            mexErrMsgIdAndTxt("spacearm:error", "no flexible base: call set_flexible_base first");
        doubles(prhs[2], "y", &len); /* checks the type */
        b = doubles(prhs[3], "tau", &len2);
        plhs[0] = mxDuplicateArray(prhs[2]);
        o = mxGetPr(plhs[0]);
        check(spacearm_flexible_base_step(s->flex, o, len, b, len2, scalar(prhs[4], "h")));
    } else if (!strcmp(cmd, "derivative")) {
        /* spacearm_mex('derivative', handle, x, nu, key, frame, nu_dot, tau) */
        char *key;
        size_t rows = 0, cols = 0;
        int status;
        set_state(s, nrhs, prhs);
        need(nrhs, 8, "spacearm_mex('derivative', handle, x, nu, key, frame, nu_dot, tau)");
        a = doubles(prhs[6], "nu_dot", &len);
        b = doubles(prhs[7], "tau", &len2);
        key = text(prhs[4], "key");
        status = spacearm_eval_derivative(s->ws, key, frame_arg(prhs[5]), a, len, b, len2, NULL, 0, &rows, &cols);
        if (status == SPACEARM_OK) {
            plhs[0] = matrix(rows, cols, &o);
            status = spacearm_eval_derivative(s->ws, key, frame_arg(prhs[5]), a, len, b, len2, o, rows * cols,
                                              NULL, NULL);
        }
        mxFree(key);
        check(status);
    } else if (!strcmp(cmd, "discrete") || !strcmp(cmd, "flex_discrete")) {
        /* [y_next, A, B] = spacearm_mex('discrete' | 'flex_discrete', handle, y, tau, h, method) */
        int flex = !strcmp(cmd, "flex_discrete");
        /* the step's tangent: the root's 2 nnu, or the flexible base's (its free directions) */
        size_t nt = flex ? spacearm_flexible_base_step_tangent_dim(s->flex) : 2 * nnu;
        double *am = NULL, *bm = NULL;
        need(nrhs, 6, "spacearm_mex('discrete', handle, y, tau, h, method)");
        if (flex && !s->flex)
            mexErrMsgIdAndTxt("spacearm:error", "no flexible base: call set_flexible_base first");
        a = doubles(prhs[2], "y", &len);
        b = doubles(prhs[3], "tau", &len2);
        plhs[0] = matrix(len, 1, &o);
        if (nlhs > 1)
            plhs[1] = matrix(nt, nt, &am);
        if (nlhs > 2)
            plhs[2] = matrix(nt, n, &bm);
        if (flex)
            check(spacearm_flexible_base_discrete_step(s->flex, (int)scalar(prhs[5], "method"), a, len, b, len2,
                                                       scalar(prhs[4], "h"), o, len, am, am ? nt * nt : 0, bm,
                                                       bm ? nt * n : 0));
        else
            check(spacearm_discrete_step(s->ws, (int)scalar(prhs[5], "method"), a, len, b, len2,
                                         scalar(prhs[4], "h"), o, len, am, am ? nt * nt : 0, bm, bm ? nt * n : 0));
    } else if (!strcmp(cmd, "simulate")) {
        /* [y, T] = spacearm_mex('simulate', handle, y, keys, values): the
           library's run specification; T = [t; y] per recorded sample */
        SpacearmParams *p = NULL;
        size_t k, count = 0;
        int status;
        need(nrhs, 5, "spacearm_mex('simulate', handle, y, keys, values)");
        doubles(prhs[2], "y", &len);
        if (!mxIsCell(prhs[3]) || !mxIsCell(prhs[4]) ||
            mxGetNumberOfElements(prhs[3]) != mxGetNumberOfElements(prhs[4]))
            mexErrMsgIdAndTxt("spacearm:argument", "simulate: keys and values must be cells of one length");
        check(spacearm_params_new(&p));
        status = SPACEARM_OK;
        for (k = 0; k < mxGetNumberOfElements(prhs[3]) && status == SPACEARM_OK; k++) {
            const mxArray *v = mxGetCell(prhs[4], k);
            char *key = mxIsChar(mxGetCell(prhs[3], k)) ? mxArrayToString(mxGetCell(prhs[3], k)) : NULL;
            if (!key) {
                spacearm_params_free(p);
                mexErrMsgIdAndTxt("spacearm:argument", "simulate: parameter names must be strings");
            }
            if (mxIsChar(v)) {
                char *t = mxArrayToString(v);
                status = spacearm_params_set_text(p, key, t);
                mxFree(t);
            } else if (mxIsLogical(v) && mxGetNumberOfElements(v) == 1) {
                status = spacearm_params_set_number(p, key, mxIsLogicalScalarTrue(v) ? 1.0 : 0.0);
            } else if (mxIsDouble(v) && !mxIsComplex(v) && mxGetNumberOfElements(v) == 1) {
                status = spacearm_params_set_number(p, key, mxGetScalar(v));
            } else if (mxIsDouble(v) && !mxIsComplex(v) && (mxGetM(v) == 1 || mxGetN(v) == 1)) {
                status = spacearm_params_set_numbers(p, key, mxGetPr(v), mxGetNumberOfElements(v));
            } else if (mxIsDouble(v) && !mxIsComplex(v)) {
                status = spacearm_params_set_matrix(p, key, mxGetM(v), mxGetN(v), mxGetPr(v),
                                                    mxGetNumberOfElements(v));
            } else {
                mxFree(key);
                spacearm_params_free(p);
                mexErrMsgIdAndTxt("spacearm:argument", "simulate: each value is a number, numbers or a name");
            }
            mxFree(key);
        }
        plhs[0] = mxDuplicateArray(prhs[2]);
        o = mxGetPr(plhs[0]);
        if (status == SPACEARM_OK && nlhs > 1) {
            /* a first run sizes the recording (a run is deterministic), the second fills it */
            status = spacearm_simulate(s->ws, p, o, len, NULL, 0, &count);
            if (status == SPACEARM_OK) {
                memcpy(o, mxGetPr(prhs[2]), len * sizeof(double));
                plhs[1] = matrix(1 + len, count, &o2);
                status = spacearm_simulate(s->ws, p, o, len, o2, (1 + len) * count, &count);
            }
        } else if (status == SPACEARM_OK) {
            status = spacearm_simulate(s->ws, p, o, len, NULL, 0, NULL);
        }
        spacearm_params_free(p);
        check(status);
    } else if (!strcmp(cmd, "step")) {
        need(nrhs, 5, "spacearm_mex('step', handle, y, tau, h)");
        doubles(prhs[2], "y", &len); /* checks the type */
        b = doubles(prhs[3], "tau", &len2);
        plhs[0] = mxDuplicateArray(prhs[2]);
        o = mxGetPr(plhs[0]);
        check(spacearm_free_floating_step(s->ws, o, len, b, len2, NULL, scalar(prhs[4], "h")));
    } else {
        mexErrMsgIdAndTxt("spacearm:usage", "spacearm_mex: unknown command `%s`", cmd);
    }
    mxFree(cmd);
}
