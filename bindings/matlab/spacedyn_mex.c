/*
 * spacedyn_mex.c: the SpaceDyn-compatible commands of the MEX gateway
 * (spacearm_mex('sd_*', LP, SV, ...), called by the functions in
 * bindings/matlab/spacedyn/, never by users). Included by spacearm_mex.c
 * (one gateway, one translation unit); not compiled on its own.
 *
 * SpaceDyn's model is its link-parameter struct LP, its state the struct
 * SV. Each LP is converted to a spacearm model once (the URDF text of
 * lp2urdf(LP, '', 'internal'), loaded by the C library) and cached; the
 * cache key is the LP's whole contents (every field, compared byte for
 * byte on every call, so an edited LP gets a new model).
 *
 * The internal model puts the base frame at the base centroid with SV.A0's
 * axes, so spacearm's state is SpaceDyn's without conversion
 * (docs/MIGRATION.md): r_b = R0, A_b = A0, nu = [v0; w0; qd] (world),
 * nu_dot = [vd0; wd0; qdd], [F_b; T_b] = [F0; T0] about R0; link i's frame
 * `link<i>` sits at joint i (slid by q_i for a prismatic joint), its
 * centroid at -cc(:,i,i) in it, and the frame `sd_end<i>` at link i's end
 * point (ce(:,i), Qe(:,i)).
 *
 * spacearm numbers its joints depth-first; a SpaceDyn LP may number its
 * links in another order (two arms' links interleaved: SpaceDyn needs only
 * each link's parent before it). Joint i of the LP is then joint sp[i] of
 * spacearm (found by its name `joint<i>`), and every joint-space array
 * (q, qd, qdd, tau, the joint rows and columns of HH, the columns of the
 * Jacobians) is mapped through sp[] on the way in and out, so that SV and
 * the results keep SpaceDyn's numbering.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define MAX_LP 16

typedef struct {
    mxArray *lp;      /* persistent copy of the LP: the cache key */
    int slot;         /* into slots[] */
    size_t n;         /* LP.num_q */
    int *link_frame;  /* frame `link<i>`, i = 1..n */
    int *end_frame;   /* frame `sd_end<i>` */
    int *se;          /* LP.SE(i) == 1 */
    int *prismatic;   /* LP.J_type(i) == 'P' */
    size_t *sp;       /* spacearm's joint index of the LP's joint i */
    double *cc;       /* cc(:,i,i), 3 x n */
    double *wrench;   /* scratch: 6 x n wrenches */
    int *ids;         /* scratch: their frames */
    double *scratch;  /* scratch: 36 + 6 (6 + n) doubles */
    double *mapped;   /* scratch: (6 + n)^2 + 2 (6 + n) doubles, arrays in spacearm's order */
} LpEntry;

static LpEntry lps[MAX_LP];
static int lp_count = 0;

/* Whether two arrays hold the same contents (class, size, fields, bytes). */
static int same_array(const mxArray *a, const mxArray *b)
{
    size_t k, n;
    if (!a || !b)
        return a == b;
    if (mxGetClassID(a) != mxGetClassID(b) || mxGetNumberOfDimensions(a) != mxGetNumberOfDimensions(b))
        return 0;
    if (memcmp(mxGetDimensions(a), mxGetDimensions(b), mxGetNumberOfDimensions(a) * sizeof(mwSize)))
        return 0;
    n = mxGetNumberOfElements(a);
    if (mxIsStruct(a)) {
        int f, nf = mxGetNumberOfFields(a);
        if (nf != mxGetNumberOfFields(b))
            return 0;
        for (f = 0; f < nf; f++) {
            if (strcmp(mxGetFieldNameByNumber(a, f), mxGetFieldNameByNumber(b, f)))
                return 0;
            for (k = 0; k < n; k++)
                if (!same_array(mxGetFieldByNumber(a, k, f), mxGetFieldByNumber(b, k, f)))
                    return 0;
        }
        return 1;
    }
    if (mxIsCell(a)) {
        for (k = 0; k < n; k++)
            if (!same_array(mxGetCell(a, k), mxGetCell(b, k)))
                return 0;
        return 1;
    }
    if (mxIsComplex(a) || mxIsComplex(b) || mxIsSparse(a) || mxIsSparse(b))
        return 0;
    return !n || !memcmp(mxGetData(a), mxGetData(b), n * mxGetElementSize(a));
}

static void *sd_alloc(size_t count, size_t size)
{
    void *p = calloc(count ? count : 1, size);
    if (!p)
        mexErrMsgIdAndTxt("spacearm:error", "out of memory");
    return p;
}

static void lp_entry_free(LpEntry *e)
{
    if (e->lp)
        mxDestroyArray(e->lp);
    if (e->slot >= 0 && slots[e->slot].model) {
        spacearm_workspace_free(slots[e->slot].ws);
        spacearm_model_free(slots[e->slot].model);
        slots[e->slot].ws = NULL;
        slots[e->slot].model = NULL;
    }
    free(e->link_frame);
    free(e->end_frame);
    free(e->se);
    free(e->prismatic);
    free(e->sp);
    free(e->cc);
    free(e->wrench);
    free(e->ids);
    free(e->scratch);
    free(e->mapped);
    memset(e, 0, sizeof *e);
    e->slot = -1;
}

static void lp_free_all(void)
{
    int k;
    for (k = 0; k < lp_count; k++)
        lp_entry_free(&lps[k]);
    lp_count = 0;
}

static const mxArray *lp_field(const mxArray *lp, const char *name)
{
    const mxArray *f = mxGetField(lp, 0, name);
    if (!f)
        mexErrMsgIdAndTxt("spacearm:error", "LP has no field `%s` (a SpaceDyn LP struct needs it)", name);
    return f;
}

/* Converts and loads `lp` (a cache miss) into entry `e`. */
static void lp_load(LpEntry *e, const mxArray *lp)
{
    mxArray *out[1] = {NULL}, *in[3];
    char *urdf, name[32];
    const mxArray *f;
    size_t i, n;
    int k, status, id;
    SpacearmModel *model = NULL;
    SpacearmWorkspace *ws = NULL;

    in[0] = (mxArray *)lp;
    in[1] = mxCreateString("");
    in[2] = mxCreateString("internal");
    mexCallMATLAB(1, out, 3, in, "lp2urdf"); /* errors propagate: lp2urdf checks the LP */
    mxDestroyArray(in[1]);
    mxDestroyArray(in[2]);
    urdf = mxArrayToString(out[0]);
    status = spacearm_model_from_urdf_string(urdf, NULL, &model);
    mxFree(urdf);
    check(status);
    status = spacearm_workspace_new(model, &ws);
    if (status != SPACEARM_OK) {
        spacearm_model_free(model);
        check(status);
    }
    for (k = 0; k < MAX_MODELS && slots[k].model; k++)
        ;
    if (k == MAX_MODELS) {
        spacearm_workspace_free(ws);
        spacearm_model_free(model);
        mexErrMsgIdAndTxt("spacearm:error", "too many models loaded (%d)", MAX_MODELS);
    }
    slots[k].model = model;
    slots[k].ws = ws;
    if (!exit_registered) {
        mexAtExit(free_all);
        exit_registered = 1;
    }
    e->slot = k;
    n = spacearm_model_nv(model);
    e->n = n;
    e->link_frame = sd_alloc(n, sizeof(int));
    e->end_frame = sd_alloc(n, sizeof(int));
    e->se = sd_alloc(n, sizeof(int));
    e->prismatic = sd_alloc(n, sizeof(int));
    e->sp = sd_alloc(n, sizeof(size_t));
    e->cc = sd_alloc(3 * n, sizeof(double));
    e->wrench = sd_alloc(6 * n, sizeof(double));
    e->ids = sd_alloc(n, sizeof(int));
    e->scratch = sd_alloc(36 + 6 * (6 + n), sizeof(double));
    e->mapped = sd_alloc((6 + n) * (6 + n) + 2 * (6 + n), sizeof(double));
    for (i = 0; i < n; i++) { /* spacearm numbers its joints depth-first */
        size_t k;
        sprintf(name, "joint%d", (int)i + 1);
        for (k = 0; k < n && strcmp(spacearm_model_joint_name(model, k), name); k++)
            ;
        if (k == n) {
            lp_entry_free(e);
            mexErrMsgIdAndTxt("spacearm:error", "the model of the LP has no joint `%s`", name);
        }
        e->sp[i] = k;
    }
    f = lp_field(lp, "SE");
    for (i = 0; i < n; i++) {
        sprintf(name, "link%d", (int)i + 1);
        check(spacearm_model_frame_id(model, name, &id));
        e->link_frame[i] = id;
        sprintf(name, "sd_end%d", (int)i + 1);
        check(spacearm_model_frame_id(model, name, &id));
        e->end_frame[i] = id;
        e->se[i] = mxGetPr(f)[i] == 1;
        e->prismatic[i] = mxGetChars(lp_field(lp, "J_type"))[i] == 'P';
    }
    f = lp_field(lp, "cc");
    for (i = 0; i < n; i++) {
        int r;
        for (r = 0; r < 3; r++)
            e->cc[3 * i + r] = mxGetPr(f)[r + 3 * i + 3 * n * i];
    }
    e->lp = mxDuplicateArray(lp);
    mexMakeArrayPersistent(e->lp);
    mxDestroyArray(out[0]);
}

/* The cached model of `lp`, converting it on a miss. */
static LpEntry *lp_entry(const mxArray *lp)
{
    int k;
    LpEntry *e;
    if (!mxIsStruct(lp) || mxGetNumberOfElements(lp) != 1)
        mexErrMsgIdAndTxt("spacearm:error", "LP must be a SpaceDyn link-parameter struct (1 x 1)");
    for (k = 0; k < lp_count; k++)
        if (same_array(lps[k].lp, lp))
            return &lps[k];
    if (lp_count == MAX_LP) { /* evict the oldest */
        lp_entry_free(&lps[0]);
        memmove(&lps[0], &lps[1], (MAX_LP - 1) * sizeof(LpEntry));
        lp_count--;
    }
    e = &lps[lp_count];
    memset(e, 0, sizeof *e);
    e->slot = -1;
    lp_load(e, lp);
    lp_count++;
    return e;
}

/* SpaceDyn's joint-space vector `in` (n, the LP's order) into spacearm's order. */
static void to_spacearm(const LpEntry *e, const double *in, double *out)
{
    size_t i;
    for (i = 0; i < e->n; i++)
        out[e->sp[i]] = in[i];
}

/* spacearm's joint-space vector `in` (n) into the LP's order. */
static void from_spacearm(const LpEntry *e, const double *in, double *out)
{
    size_t i;
    for (i = 0; i < e->n; i++)
        out[i] = in[e->sp[i]];
}

/* The columns of a 6 x n matrix (column-major, spacearm's joint order) in the LP's order. */
static void columns_from_spacearm(const LpEntry *e, const double *in, double *out)
{
    size_t i;
    for (i = 0; i < e->n; i++)
        memcpy(out + 6 * i, in + 6 * e->sp[i], 6 * sizeof(double));
}

/* The entry of spacearm's [base (6); joints (n)] vector holding the LP's entry a. */
static size_t sd_index(const LpEntry *e, size_t a)
{
    return a < 6 ? a : 6 + e->sp[a - 6];
}

/* SV.<name>, a finite real vector or matrix of `count` entries. */
static const double *sv_field(const mxArray *sv, const char *name, size_t count, const char *size_text)
{
    const mxArray *f;
    size_t k, len;
    const double *p;
    if (!mxIsStruct(sv) || mxGetNumberOfElements(sv) != 1)
        mexErrMsgIdAndTxt("spacearm:error", "SV must be a SpaceDyn state struct (1 x 1; make it with init_SV(LP))");
    f = mxGetField(sv, 0, name);
    if (!f)
        mexErrMsgIdAndTxt("spacearm:error", "SV has no field `%s` (make SV with init_SV(LP))", name);
    if (!mxIsDouble(f) || mxIsComplex(f) || mxIsSparse(f))
        mexErrMsgIdAndTxt("spacearm:error", "SV.%s must be a real double array", name);
    len = mxGetNumberOfElements(f);
    if (len != count)
        mexErrMsgIdAndTxt("spacearm:error", "SV.%s has %d entries where the LP needs %d (%s)", name, (int)len,
                          (int)count, size_text);
    p = mxGetPr(f);
    for (k = 0; k < len; k++)
        if (!isfinite(p[k]))
            mexErrMsgIdAndTxt("spacearm:error", "SV.%s(%d) is %s (every entry must be finite)", name, (int)k + 1,
                              isnan(p[k]) ? "NaN" : "infinite");
    return p;
}

/* A global of the workspace (Gravity, d_time), or NULL when unset or empty. */
static const double *global_value(const char *name, size_t count)
{
    const mxArray *g = mexGetVariablePtr("global", name);
    size_t k;
    if (!g || mxIsEmpty(g))
        return NULL;
    if (!mxIsDouble(g) || mxIsComplex(g) || mxGetNumberOfElements(g) != count)
        mexErrMsgIdAndTxt("spacearm:error", "the global `%s` must be %d real numbers", name, (int)count);
    for (k = 0; k < count; k++)
        if (!isfinite(mxGetPr(g)[k]))
            mexErrMsgIdAndTxt("spacearm:error", "the global `%s` is not finite", name);
    return mxGetPr(g);
}

/* The unit quaternion [w, x, y, z] of a rotation matrix (column-major). */
static void quaternion_of(const double *a, double *qt)
{
    double t = a[0] + a[4] + a[8], s, norm, err = 0;
    int i, j, k;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            double d = (i == j) ? -1 : 0;
            for (k = 0; k < 3; k++)
                d += a[k + 3 * i] * a[k + 3 * j];
            err = fmax(err, fabs(d));
        }
    if (!(err <= 1e-6))
        mexErrMsgIdAndTxt("spacearm:error", "SV.A0 is not a rotation matrix (max |A0' A0 - E| = %g)", err);
#define A(r, c) a[(r) + 3 * (c)]
    if (t > 0) {
        s = 2 * sqrt(1 + t);
        qt[0] = s / 4;
        qt[1] = (A(2, 1) - A(1, 2)) / s;
        qt[2] = (A(0, 2) - A(2, 0)) / s;
        qt[3] = (A(1, 0) - A(0, 1)) / s;
    } else if (A(0, 0) > A(1, 1) && A(0, 0) > A(2, 2)) {
        s = 2 * sqrt(1 + A(0, 0) - A(1, 1) - A(2, 2));
        qt[0] = (A(2, 1) - A(1, 2)) / s;
        qt[1] = s / 4;
        qt[2] = (A(0, 1) + A(1, 0)) / s;
        qt[3] = (A(0, 2) + A(2, 0)) / s;
    } else if (A(1, 1) > A(2, 2)) {
        s = 2 * sqrt(1 + A(1, 1) - A(0, 0) - A(2, 2));
        qt[0] = (A(0, 2) - A(2, 0)) / s;
        qt[1] = (A(0, 1) + A(1, 0)) / s;
        qt[2] = s / 4;
        qt[3] = (A(1, 2) + A(2, 1)) / s;
    } else {
        s = 2 * sqrt(1 + A(2, 2) - A(0, 0) - A(1, 1));
        qt[0] = (A(1, 0) - A(0, 1)) / s;
        qt[1] = (A(0, 2) + A(2, 0)) / s;
        qt[2] = (A(1, 2) + A(2, 1)) / s;
        qt[3] = s / 4;
    }
#undef A
    norm = sqrt(qt[0] * qt[0] + qt[1] * qt[1] + qt[2] * qt[2] + qt[3] * qt[3]);
    for (i = 0; i < 4; i++)
        qt[i] /= norm;
}

/* The rotation matrix (column-major) of a unit quaternion [w, x, y, z]. */
static void rotation_of(const double *qt, double *a)
{
    double w = qt[0], x = qt[1], y = qt[2], z = qt[3];
    a[0] = 1 - 2 * (y * y + z * z);
    a[1] = 2 * (x * y + w * z);
    a[2] = 2 * (x * z - w * y);
    a[3] = 2 * (x * y - w * z);
    a[4] = 1 - 2 * (x * x + z * z);
    a[5] = 2 * (y * z + w * x);
    a[6] = 2 * (x * z + w * y);
    a[7] = 2 * (y * z - w * x);
    a[8] = 1 - 2 * (x * x + y * y);
}

/* Writes y = [R0; Q0; q; v0; w0; qd] from SV (velocities when `moving`). */
static void sv_state(const LpEntry *e, const mxArray *sv, double *y, int moving)
{
    size_t n = e->n;
    memcpy(y, sv_field(sv, "R0", 3, "3 x 1"), 3 * sizeof(double));
    quaternion_of(sv_field(sv, "A0", 9, "3 x 3"), y + 3);
    to_spacearm(e, sv_field(sv, "q", n, "LP.num_q x 1"), y + 7);
    if (moving) {
        memcpy(y + 7 + n, sv_field(sv, "v0", 3, "3 x 1"), 3 * sizeof(double));
        memcpy(y + 10 + n, sv_field(sv, "w0", 3, "3 x 1"), 3 * sizeof(double));
        to_spacearm(e, sv_field(sv, "qd", n, "LP.num_q x 1"), y + 13 + n);
    }
}

/* Sets the workspace's state from SV, its gravity from the global Gravity
 * (the global Ez, when set, must be [0; 0; 1]: the joint axes). */
static Slot *sd_state(const LpEntry *e, const mxArray *sv, int moving, double *y)
{
    Slot *s = &slots[e->slot];
    const double *ez = global_value("Ez", 3);
    if (ez && (ez[0] != 0 || ez[1] != 0 || ez[2] != 1))
        mexErrMsgIdAndTxt("spacearm:error",
                          "Ez = [%g; %g; %g]: spacearm's SpaceDyn functions take the joint axes along z (Ez = [0;0;1])",
                          ez[0], ez[1], ez[2]);
    sv_state(e, sv, y, moving);
    check(spacearm_workspace_set_state(s->ws, y, 7 + e->n, moving ? y + 7 + e->n : NULL, moving ? 6 + e->n : 0));
    check(spacearm_workspace_set_gravity(s->ws, global_value("Gravity", 3)));
    return s;
}

/* The end-point wrenches SV.Fe, SV.Te (3 x n, world; the links with an end
 * point, LP.SE(i) = 1, as SpaceDyn reads them), times `sign`. */
static void sd_wrenches(const LpEntry *e, Slot *s, const mxArray *sv, double sign)
{
    size_t n = e->n, i, count = 0;
    const double *fe = NULL, *te = NULL;
    int r;
    if (mxGetField(sv, 0, "Fe"))
        fe = sv_field(sv, "Fe", 3 * n, "3 x LP.num_q");
    if (mxGetField(sv, 0, "Te"))
        te = sv_field(sv, "Te", 3 * n, "3 x LP.num_q");
    for (i = 0; i < n && (fe || te); i++) {
        if (!e->se[i])
            continue;
        for (r = 0; r < 3; r++) {
            e->wrench[6 * count + r] = fe ? sign * fe[3 * i + r] : 0;
            e->wrench[6 * count + 3 + r] = te ? sign * te[3 * i + r] : 0;
        }
        e->ids[count++] = e->end_frame[i];
    }
    check(spacearm_workspace_set_wrenches(s->ws, e->ids, count, e->wrench, 6 * count));
}

/* The end link of a SpaceDyn joint list (the last entry, 1-based). */
static size_t sd_last_joint(const LpEntry *e, const mxArray *joints)
{
    size_t len;
    const double *j = doubles(joints, "joints", &len);
    double k = len ? j[len - 1] : 0;
    if (!len || k != floor(k) || k < 1 || k > (double)e->n)
        mexErrMsgIdAndTxt("spacearm:error", "joints must list link numbers 1 .. LP.num_q = %d (as j_num gives)",
                          (int)e->n);
    return (size_t)k - 1;
}

/* The link of SpaceDyn's end point number num_e (1-based, in link order). */
static size_t sd_end_link(const LpEntry *e, const mxArray *num)
{
    double k = scalar(num, "num_e");
    size_t i;
    int seen = 0;
    for (i = 0; i < e->n; i++)
        if (e->se[i] && ++seen == (int)k && k == floor(k))
            return i;
    mexErrMsgIdAndTxt("spacearm:error", "num_e = %g: the LP has %d end points (LP.SE)", k, seen);
    return 0;
}

/* out = R * v (R column-major 3 x 3). */
static void rotate(const double *r, const double *v, double *out)
{
    int i;
    for (i = 0; i < 3; i++)
        out[i] = r[i] * v[0] + r[i + 3] * v[1] + r[i + 6] * v[2];
}

static void cross3(const double *a, const double *b, double *out)
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* [AA, RR] at the workspace's state into out[0], out[1]: each link's
 * link-to-inertial rotation (3 x 3n) and centroid (3 x n), inertial. */
static void sd_aa_rr(const LpEntry *e, Slot *s, mxArray *out[])
{
    double p[3], rot[9], off[3], *o, *o2;
    size_t i;
    int r;
    out[0] = matrix(3, 3 * e->n, &o);
    out[1] = matrix(3, e->n, &o2);
    for (i = 0; i < e->n; i++) {
        check(spacearm_frame_pose(s->ws, e->link_frame[i], p, 3, rot, 9));
        memcpy(o + 9 * i, rot, sizeof rot);
        rotate(rot, e->cc + 3 * i, off);
        for (r = 0; r < 3; r++)
            o2[3 * i + r] = p[r] - off[r];
    }
}

/* One RK4 step of h s from y through the library's run specification
 * (spacearm_simulate: the law `constant` with tau, the base wrench held,
 * the workspace's gravity and end-point wrenches), as SpaceDyn's
 * f_dyn_rk2 steps. */
static void sd_run_step(Slot *s, double *y, size_t y_len, const double *tau, size_t n, const double *base, double h)
{
    SpacearmParams *p = NULL;
    int status;
    check(spacearm_params_new(&p));
    status = spacearm_params_set_text(p, "law", "constant");
    if (status == SPACEARM_OK)
        status = spacearm_params_set_numbers(p, "tau", tau, n);
    if (status == SPACEARM_OK)
        status = spacearm_params_set_numbers(p, "base_wrench", base, 6);
    if (status == SPACEARM_OK)
        status = spacearm_params_set_text(p, "integrator", "rk4");
    if (status == SPACEARM_OK)
        status = spacearm_params_set_number(p, "duration", h);
    if (status == SPACEARM_OK)
        status = spacearm_params_set_number(p, "dt", h);
    if (status == SPACEARM_OK)
        status = spacearm_simulate(s->ws, p, y, y_len, NULL, 0, NULL);
    spacearm_params_free(p);
    check(status);
}

static void spacedyn_command(const char *cmd, int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    LpEntry *e;
    Slot *s;
    size_t n, nnu, i;
    double *o, *o2, *y;
    int r;

    need(nrhs, 3, "spacearm_mex('sd_...', LP, SV, ...)");
    e = lp_entry(prhs[1]);
    n = e->n;
    nnu = 6 + n;
    y = mxCalloc(13 + 2 * n, sizeof(double));
    if (!strcmp(cmd, "sd_aa_pos")) { /* [AA, RR] */
        s = sd_state(e, prhs[2], 0, y);
        sd_aa_rr(e, s, plhs);
    } else if (!strcmp(cmd, "sd_hh")) {
        s = sd_state(e, prhs[2], 0, y);
        size_t a, b;
        plhs[0] = matrix(nnu, nnu, &o);
        check(spacearm_crba(s->ws, e->mapped, nnu * nnu));
        for (b = 0; b < nnu; b++)
            for (a = 0; a < nnu; a++)
                o[a + nnu * b] = e->mapped[sd_index(e, a) + nnu * sd_index(e, b)];
    } else if (!strcmp(cmd, "sd_je") || !strcmp(cmd, "sd_kin_e") || !strcmp(cmd, "sd_gj")) {
        size_t k;
        need(nrhs, 4, "spacearm_mex(command, LP, SV, joints or num_e)");
        k = strcmp(cmd, "sd_gj") ? sd_last_joint(e, prhs[3]) : sd_end_link(e, prhs[3]);
        s = sd_state(e, prhs[2], 0, y);
        if (!strcmp(cmd, "sd_kin_e")) {
            plhs[0] = matrix(3, 1, &o);
            plhs[1] = matrix(3, 3, &o2);
            check(spacearm_frame_pose(s->ws, e->end_frame[k], o, 3, o2, 9));
        } else if (!strcmp(cmd, "sd_gj")) {
            plhs[0] = matrix(6, n, &o);
            check(spacearm_generalized_jacobian(s->ws, e->end_frame[k], e->mapped, 6 * n));
            columns_from_spacearm(e, e->mapped, o);
        } else { /* calc_je: the columns of the listed joints */
            size_t len, c;
            const double *j = doubles(prhs[3], "joints", &len);
            plhs[0] = matrix(6, n, &o);
            check(spacearm_frame_jacobian(s->ws, e->end_frame[k], e->scratch, 36, e->scratch + 36, 6 * n));
            for (c = 0; c < len; c++) {
                size_t col = (size_t)j[c] - 1;
                if (j[c] != floor(j[c]) || j[c] < 1 || col >= n)
                    mexErrMsgIdAndTxt("spacearm:error", "joints must list link numbers 1 .. LP.num_q = %d",
                                      (int)n);
                memcpy(o + 6 * col, e->scratch + 36 + 6 * e->sp[col], 6 * sizeof(double));
            }
        }
    } else if (!strcmp(cmd, "sd_kin_j")) { /* [POS_j, ORI_j] of the listed joints */
        size_t len, c;
        const double *j;
        double p[3], rot[9];
        need(nrhs, 4, "spacearm_mex('sd_kin_j', LP, SV, joints)");
        sd_last_joint(e, prhs[3]);
        j = doubles(prhs[3], "joints", &len);
        s = sd_state(e, prhs[2], 0, y);
        plhs[0] = matrix(3, len, &o);
        plhs[1] = matrix(3, 3 * len, &o2);
        for (c = 0; c < len; c++) {
            size_t k = (size_t)j[c] - 1;
            if (j[c] != floor(j[c]) || j[c] < 1 || k >= n)
                mexErrMsgIdAndTxt("spacearm:error", "joints must list link numbers 1 .. LP.num_q = %d", (int)n);
            check(spacearm_frame_pose(s->ws, e->link_frame[k], p, 3, rot, 9));
            /* a prismatic joint's point is before the slide: p - A_i Ez q_i */
            for (r = 0; r < 3; r++)
                o[3 * c + r] = p[r] - (e->prismatic[k] ? rot[6 + r] * y[7 + e->sp[k]] : 0);
            memcpy(o2 + 9 * c, rot, sizeof rot);
        }
    } else if (!strcmp(cmd, "sd_vel") || !strcmp(cmd, "sd_acc")) {
        /* [vv, ww] or [vd, wd]: link centroids' velocities or accelerations */
        double p[3], rot[9], off[3], t1[3], t2[3], tw[6], ac[6], *acc = NULL;
        int accel = !strcmp(cmd, "sd_acc");
        s = sd_state(e, prhs[2], 1, y);
        if (accel) {
            acc = e->scratch;
            memcpy(acc, sv_field(prhs[2], "vd0", 3, "3 x 1"), 3 * sizeof(double));
            memcpy(acc + 3, sv_field(prhs[2], "wd0", 3, "3 x 1"), 3 * sizeof(double));
            to_spacearm(e, sv_field(prhs[2], "qdd", n, "LP.num_q x 1"), acc + 6);
        }
        plhs[0] = matrix(3, n, &o);
        plhs[1] = matrix(3, n, &o2);
        for (i = 0; i < n; i++) {
            check(spacearm_frame_pose(s->ws, e->link_frame[i], p, 3, rot, 9));
            check(spacearm_frame_motion(s->ws, e->link_frame[i], acc, accel ? nnu : 0, tw, 6, ac, 6));
            rotate(rot, e->cc + 3 * i, off); /* centroid = origin - off */
            for (r = 0; r < 3; r++)
                off[r] = -off[r];
            if (!accel) { /* v_c = v + w x r */
                cross3(tw + 3, off, t1);
                for (r = 0; r < 3; r++) {
                    o[3 * i + r] = tw[r] + t1[r];
                    o2[3 * i + r] = tw[3 + r];
                }
            } else { /* a_c = a + wd x r + w x (w x r) */
                cross3(ac + 3, off, t1);
                cross3(tw + 3, off, t2);
                cross3(tw + 3, t2, off);
                for (r = 0; r < 3; r++) {
                    o[3 * i + r] = ac[r] + t1[r] + off[r];
                    o2[3 * i + r] = ac[3 + r];
                }
            }
        }
    } else if (!strcmp(cmd, "sd_rne")) { /* SpaceDyn's r_ne: the end-point loads are reactions (+J' [Fe; Te]) */
        double *acc = e->scratch;
        s = sd_state(e, prhs[2], 1, y);
        memcpy(acc, sv_field(prhs[2], "vd0", 3, "3 x 1"), 3 * sizeof(double));
        memcpy(acc + 3, sv_field(prhs[2], "wd0", 3, "3 x 1"), 3 * sizeof(double));
        to_spacearm(e, sv_field(prhs[2], "qdd", n, "LP.num_q x 1"), acc + 6);
        sd_wrenches(e, s, prhs[2], -1);
        plhs[0] = matrix(nnu, 1, &o);
        check(spacearm_inverse_dynamics(s->ws, acc, nnu, e->mapped, nnu));
        memcpy(o, e->mapped, 6 * sizeof(double));
        from_spacearm(e, e->mapped + 6, o + 6);
    } else if (!strcmp(cmd, "sd_fdyn") || !strcmp(cmd, "sd_rk")) {
        double base[6];
        const double *tau;
        s = sd_state(e, prhs[2], 1, y);
        to_spacearm(e, sv_field(prhs[2], "tau", n, "LP.num_q x 1"), e->mapped);
        tau = e->mapped;
        memcpy(base, sv_field(prhs[2], "F0", 3, "3 x 1"), 3 * sizeof(double));
        memcpy(base + 3, sv_field(prhs[2], "T0", 3, "3 x 1"), 3 * sizeof(double));
        sd_wrenches(e, s, prhs[2], 1);
        if (!strcmp(cmd, "sd_fdyn")) { /* [vd0, wd0, qdd, AA, RR] */
            double *acc = e->scratch;
            check(spacearm_forward_dynamics(s->ws, tau, n, base, acc, nnu));
            plhs[0] = matrix(3, 1, &o);
            memcpy(o, acc, 3 * sizeof(double));
            plhs[1] = matrix(3, 1, &o);
            memcpy(o, acc + 3, 3 * sizeof(double));
            plhs[2] = matrix(n, 1, &o);
            from_spacearm(e, acc + 6, o);
            if (nlhs > 3) /* SpaceDyn's f_dyn refreshes SV.AA and SV.RR (its calc_aa, calc_pos) */
                sd_aa_rr(e, s, plhs + 3);
        } else { /* one step of d_time: [R0, A0, q, v0, w0, qd, Q_end, Q_start] */
            const double *h = global_value("d_time", 1);
            double q_start[4];
            if (!h)
                mexErrMsgIdAndTxt("spacearm:error", "the global `d_time` (the step, s) is not set");
            memcpy(q_start, y + 3, sizeof q_start);
            sd_run_step(s, y, 13 + 2 * n, tau, n, base, h[0]);
            plhs[0] = matrix(3, 1, &o);
            memcpy(o, y, 3 * sizeof(double));
            plhs[1] = matrix(3, 3, &o);
            rotation_of(y + 3, o);
            plhs[2] = matrix(n, 1, &o);
            from_spacearm(e, y + 7, o);
            plhs[3] = matrix(3, 1, &o);
            memcpy(o, y + 7 + n, 3 * sizeof(double));
            plhs[4] = matrix(3, 1, &o);
            memcpy(o, y + 10 + n, 3 * sizeof(double));
            plhs[5] = matrix(n, 1, &o);
            from_spacearm(e, y + 13 + n, o);
            plhs[6] = matrix(4, 1, &o); /* the base quaternions [w; x; y; z] after and before */
            memcpy(o, y + 3, 4 * sizeof(double));
            plhs[7] = matrix(4, 1, &o);
            memcpy(o, q_start, 4 * sizeof(double));
        }
    } else {
        mexErrMsgIdAndTxt("spacearm:usage", "spacearm_mex: unknown command `%s`", cmd);
    }
    (void)nlhs;
    mxFree(y);
}
