"""spacearm: dynamics and reaction-null-space control of manipulators on
free-floating and flexible bases (Rust, through PyO3 and numpy).

World frame and SpaceDyn's conventions throughout: the generalized velocity
is nu = [v_b; w_b; qd] (6 + n), v_b the world velocity of the base origin,
w_b the world angular velocity of the base, joints in ``model.joint_names``
order; quaternions are [w, x, y, z], world-from-base.

Every function that takes a :class:`State` also takes a batch: a State whose
arrays have a leading dimension N (``State(q=np.zeros((N, n)))``). The loop
over the states runs in Rust, on several threads for large N
(:func:`set_num_threads`), with the GIL released; results get the same
leading N.

Errors: ``ValueError`` for bad input (shapes, NaN, unknown frame names),
:class:`ModelError` (a ``ValueError``) for a robot that does not load,
:class:`SpacearmError` (a ``RuntimeError``) for a failed computation, each
with the one-line message of the Rust library.
"""

import json as _json

import numpy as _np

from . import _spacearm as _native
from ._spacearm import ModelError, SpacearmError, num_threads, set_num_threads
from ._state import State
from ._spacedyn import calc_gj, calc_hh, calc_je, f_dyn, f_kin_e, r_ne

__all__ = [
    "Model",
    "FlexibleBase",
    "State",
    "ModelError",
    "SpacearmError",
    "set_num_threads",
    "num_threads",
    "sweep_header",
    "sweep_rows",
    "ik",
    "reach",
    "ets7_run",
    "ets7_path_b",
    "calc_hh",
    "r_ne",
    "f_dyn",
    "calc_gj",
    "calc_je",
    "f_kin_e",
]

__version__ = "0.2.0"


def _wrenches(wrenches):
    """[(frame, force, torque)] from a dict {frame: (force, torque)} or a list."""
    if wrenches is None:
        return []
    items = wrenches.items() if isinstance(wrenches, dict) else wrenches
    out = []
    for item in items:
        if isinstance(wrenches, dict):
            frame, (force, torque) = item
        else:
            frame, force, torque = item
        out.append((str(frame), _vec3(force, "force"), _vec3(torque, "torque")))
    return out


def _vec3(x, name):
    a = _np.asarray(x, dtype=float).reshape(-1)
    if a.shape != (3,):
        raise ValueError(f"`{name}` must have 3 entries, got shape {_np.shape(x)}")
    return [float(v) for v in a]


def _arr(x, name):
    try:
        return _np.ascontiguousarray(x, dtype=_np.float64)
    except (TypeError, ValueError) as e:
        raise ValueError(f"`{name}` is not an array of numbers: {e}") from None


class Model:
    """A robot loaded from URDF: the constant part (Pinocchio's Model).

    Picklable (the URDF text, the load options and the inertial overrides
    travel), so it can be sent to Ray workers or processes.
    """

    __slots__ = ("_m",)

    def __init__(self, native):
        if not isinstance(native, _native.Model):
            raise TypeError("use Model.from_urdf(path) or Model.from_urdf_string(text)")
        self._m = native

    @classmethod
    def from_urdf(cls, path, *, strict=False, repair=False, base_frame=None,
                  base_body=None, triangle_slack=None, root=None):
        """Loads a URDF file; the root link is the floating base.

        root: the base's root joint, "free" (default: the free-floating
        base), "planar" (an air-bearing table: world x, y and yaw) or
        "fixed" (docs/CONVENTIONS.md, "Root joint"); ``nbase`` gives m_b.
        strict: refuse doubtful data (the first warning becomes the error).
        repair: clamp physically impossible link inertias onto the nearest
        valid ones (with a warning) instead of refusing the robot.
        base_frame: express the base pose and twist at this link (rigidly
        attached to the root) instead of the root link.
        base_body: the satellite body replacing the root's inertial: a mass
        (kg; inertia of a uniform 1 m cube), or (mass, com, inertia) with com
        in the base frame (m) and inertia (3x3, about the com, kg m^2).
        Raises ModelError with the loader's one-line message.
        """
        return cls(_native.Model.from_urdf(
            str(path), strict, repair, base_frame, _base_body(base_body), triangle_slack,
            root))

    @classmethod
    def from_urdf_string(cls, text, *, strict=False, repair=False, base_frame=None,
                         base_body=None, triangle_slack=None, root=None):
        """Loads a URDF document from a string (options as :meth:`from_urdf`)."""
        return cls(_native.Model.from_urdf_string(
            text, strict, repair, base_frame, _base_body(base_body), triangle_slack, root))

    def with_link_inertial(self, link, *, mass, com=(0.0, 0.0, 0.0), inertia):
        """A copy with the inertial of ``link`` replaced: mass (kg), com (3,
        link frame, m), inertia about the com in link axes (3x3 or
        [ixx, iyy, izz, ixy, ixz, iyz], kg m^2). Checked like a URDF
        inertial (ModelError if not physical)."""
        return Model(self._m.with_link_inertial(
            str(link), float(mass), _vec3(com, "com"), _arr(inertia, "inertia")))

    def __reduce__(self):
        return (Model, (self._m,))

    def __repr__(self):
        return repr(self._m)

    name = property(lambda self: self._m.name, doc="The robot's name.")
    dof = property(lambda self: self._m.dof,
                   doc="n = n_v, the joint velocity coordinates (length of qd, tau).")
    nq = property(lambda self: self._m.nq, doc="n_q, the length of q (a quaternion counts 4).")
    nv = property(lambda self: self._m.nv, doc="n_v, the length of qd, qdd and tau.")
    q_names = property(lambda self: self._m.q_names, doc="A name per entry of q.")
    v_names = property(lambda self: self._m.v_names, doc="A name per entry of qd and tau.")
    neutral_configuration = property(
        lambda self: self._m.neutral_configuration,
        doc="The neutral q (n_q,): zeros, identity joint quaternions [1, 0, 0, 0].")
    root = property(lambda self: self._m.root,
                    doc='The base\'s root joint: "free", "planar" or "fixed".')
    nbase = property(lambda self: self._m.nbase,
                     doc="m_b, the base's degrees of freedom: 6 (free), 3 (planar), 0 (fixed).")
    joint_names = property(lambda self: self._m.joint_names, doc="Joint names in q order.")
    frame_names = property(lambda self: self._m.frame_names,
                           doc="Link and frame names accepted where a frame is named.")
    link_names = property(lambda self: self._m.link_names, doc="The URDF link names.")
    total_mass = property(lambda self: self._m.total_mass, doc="M, the total mass (kg).")
    warnings = property(lambda self: self._m.warnings, doc="The loader's warnings (lines).")
    urdf = property(lambda self: self._m.urdf, doc="The URDF text of the model.")

    def zero_state(self, n_states=None):
        """The base at the origin, identity attitude, at rest, q = 0 (a batch
        of ``n_states`` copies if given)."""
        return State.zero(self, n_states)

    # -- kinematics --------------------------------------------------------
    def center_of_mass(self, state):
        """r_g, the system centre of mass (world, m): (3,) or (N, 3)."""
        return _native.center_of_mass(self._m, state)

    def frame_pose(self, state, frame):
        """(position (3,), rotation world-from-frame (3, 3)) of ``frame``
        (SpaceDyn's f_kin_e), with a leading N for a batch."""
        p = _native.frame_quantity(self._m, state, str(frame), "pose")
        lead = p.shape[:-1]
        return p[..., :3], p[..., 3:].reshape(lead + (3, 3))

    def frame_jacobian(self, state, frame, out=None):
        """(J_b (6, m_b), J_m (6, n)) of ``frame``'s origin, rows linear then
        angular: twist = J_b [v_b; w_b] + J_m qd (on a planar root J_b's
        columns are those of the base rates [xd, yd, yaw rate], on a fixed
        root it has none). ``out``: a float64 array of shape ([N,] 6, m_b + n)
        to write [J_b | J_m] into (no allocation; the two results are views
        of it)."""
        j = _native.frame_quantity(self._m, state, str(frame), "jacobian", out)
        mb = self.nbase
        return j[..., :mb], j[..., mb:]

    def generalized_jacobian(self, state, frame):
        """J* = J_m - J_b H_b^-1 H_bm (6, n) of ``frame`` (SpaceDyn's calc_gj):
        the frame twist per joint rate with zero momentum (the root's blocks
        on a planar root, J_m on a fixed one)."""
        return _native.frame_quantity(self._m, state, str(frame), "generalized_jacobian")

    # -- dynamics ------------------------------------------------------------
    def crba(self, state, out=None):
        """H, the generalized inertia (m_b + n, m_b + n) (SpaceDyn's calc_hh;
        on a planar or fixed root the root's H_r, over [the root's base rates;
        qd]: docs/CONVENTIONS.md "Root joint"); written into ``out`` (float64,
        the result's shape) when given."""
        return _native.crba(self._m, state, out)

    def inertia_blocks(self, state):
        """H's blocks {"H_b" (m_b, m_b), "H_bm" (m_b, n), "H_m" (n, n)} (views)."""
        h = self.crba(state)
        mb = self.nbase
        return {"H_b": h[..., :mb, :mb], "H_bm": h[..., :mb, mb:], "H_m": h[..., mb:, mb:]}

    def nonlinear_effects(self, state, gravity=(0.0, 0.0, 0.0)):
        """c (m_b + n): inverse dynamics at zero acceleration (velocity terms
        and gravity, world m/s^2)."""
        return _native.nonlinear_effects(self._m, state, _vec3(gravity, "gravity"))

    def rnea(self, state, acceleration, gravity=(0.0, 0.0, 0.0), wrenches=None, out=None):
        """Inverse dynamics [F_b; T_b; tau] (m_b + n) for the acceleration
        [dv_b; dw_b; qdd] (m_b + n, world), T_b about the base origin (on a
        planar root [F_x; F_y; T_z; tau] for [xdd; ydd; yaw acc; qdd], on a
        fixed root tau for qdd).
        wrenches: {frame: (force, torque)} (world, applied at the frame
        origin) or [(frame, force, torque)]. ``out``: as in :meth:`crba`."""
        return _native.dynamics(self._m, state, "rnea", _arr(acceleration, "acceleration"),
                                _vec3(gravity, "gravity"), _wrenches(wrenches), out)

    def aba(self, state, tau, gravity=(0.0, 0.0, 0.0), wrenches=None, out=None):
        """Forward dynamics [dv_b; dw_b; qdd] (m_b + n, the root's entries as
        in :meth:`rnea`) for joint torques tau (n), no base actuation,
        external ``wrenches`` as in :meth:`rnea`,
        ``out`` as in :meth:`crba`."""
        return _native.dynamics(self._m, state, "aba", _arr(tau, "tau"),
                                _vec3(gravity, "gravity"), _wrenches(wrenches), out)

    def rnea_derivatives(self, state, acceleration, gravity=(0.0, 0.0, 0.0), wrenches=None,
                         out=None):
        """(dtau_dx, dtau_dnu, H), each (m_b + n, m_b + n): the analytic
        derivatives of :meth:`rnea` on the model's root in the tangent
        convention of docs/CONVENTIONS.md (Derivatives: columns
        [dr_b; dtheta_b (world, on the left); dq] on a free root,
        [dx; dy; dyaw (about world z, on the left); dq] on a planar root,
        dq on a fixed root, or dnu_r; rows and columns in H's order;
        ``acceleration`` m_b + n as in :meth:`rnea`). The same numbers as
        ``eval(state, derivatives=True)``'s drne_dx, drne_dnu. ``out``: a
        (3, m_b + n, m_b + n) array (leading N when batched) the three are
        written into."""
        r = _native.dynamics_derivatives(self._m, state, "rnea",
                                         _arr(acceleration, "acceleration"),
                                         _vec3(gravity, "gravity"), _wrenches(wrenches), out)
        return r[..., 0, :, :], r[..., 1, :, :], r[..., 2, :, :]

    def aba_derivatives(self, state, tau, gravity=(0.0, 0.0, 0.0), wrenches=None, out=None):
        """(dfd_dx, dfd_dnu, H^-1), each (m_b + n, m_b + n): the analytic
        derivatives of :meth:`aba` on the model's root (d nudot_r / d x_r,
        d nudot_r / d nu_r, and d nudot_r / d tau_r = H_r^-1, tau_r the
        root's [F_b; T_b; tau] entries) in the convention of
        :meth:`rnea_derivatives`; eval's dfd_dx, dfd_dnu, dfd_dtau."""
        r = _native.dynamics_derivatives(self._m, state, "aba", _arr(tau, "tau"),
                                         _vec3(gravity, "gravity"), _wrenches(wrenches), out)
        return r[..., 0, :, :], r[..., 1, :, :], r[..., 2, :, :]

    def momentum(self, state, about="base"):
        """[P; L] (6): linear momentum and angular momentum about the base
        origin (``about="base"``, H[:6] nu) or the centre of mass ("com").
        On a planar root [P_x; P_y; L_z] (3, L_z about the world z axis
        through the base origin), on a fixed root empty; "com" is a
        free-root quantity (an error on the others)."""
        return _native.momentum(self._m, state, about)

    # -- reaction null space ---------------------------------------------------
    def coupling_inertia(self, state):
        """The coupling blocks: H_b (6, 6), H_bm (6, n), H_w_tilde (3, 3, about
        the CoM), H_wm_tilde (3, n), J_Tg (3, n), r_bg (3), total_mass."""
        n = self.dof
        c = _native.coupling_inertia(self._m, state)
        lead = c.shape[:-1]
        out, at = {}, 0
        for key, shape in (("H_b", (6, 6)), ("H_bm", (6, n)), ("H_w_tilde", (3, 3)),
                           ("H_wm_tilde", (3, n)), ("J_Tg", (3, n)), ("r_bg", (3,))):
            size = int(_np.prod(shape))
            out[key] = c[..., at:at + size].reshape(lead + shape)
            at += size
        out["total_mass"] = c[..., at]
        return out

    def rns_projector(self, state, kind="attitude"):
        """P (n, n), the projector onto the RNS of H̃_ωm ("attitude") or H_bm
        ("full")."""
        return _native.rns_quantity(self._m, state, kind, "projector")

    def rns_dim(self, state, kind="attitude"):
        """(dim RNS = n - rank H, singular values of H)."""
        r = _native.rns_quantity(self._m, state, kind, "dim")
        return r[..., 0].astype(int), r[..., 1:]

    def rns_basis(self, state, kind="attitude"):
        """An orthonormal basis (n, dim) of the RNS of one state."""
        return _native.rns_quantity(self._m, state, kind, "basis")

    def reactionless_rates(self, state, xi, kind="attitude"):
        """Eq. 10: qd = P xi (n), joint rates that leave the base still."""
        return _native.reactionless_rates(self._m, state, _arr(xi, "xi"), kind)

    def suppression_rates(self, state, gain, delta_x_b, kind="attitude"):
        """Eq. 11: qd = H^+ G dx_b (n); G (k, k), dx_b (k) the base deflection
        from rest (k = 3 attitude, 6 full)."""
        return _native.suppression_rates(self._m, state, _arr(gain, "gain"),
                                         _arr(delta_x_b, "delta_x_b"), None, kind)

    def superposition_rates(self, state, gain, delta_x_b, xi, kind="attitude"):
        """Eq. 12: qd = H^+ G dx_b + P xi (n)."""
        return _native.suppression_rates(self._m, state, _arr(gain, "gain"),
                                         _arr(delta_x_b, "delta_x_b"), _arr(xi, "xi"), kind)

    def task_rates(self, state, frame, task_rate, space="angular", solver="inverse",
                   param=None):
        """Eq. 17 (space="angular": the frame's angular rate, J_w) or eq. 16
        ("linear": its velocity, J_v - J_Tg) with the base attitude held:
        qd (n) solving [H̃_ωm; J] qd = [0; task_rate]. solver: "inverse"
        (param: smallest sigma_min/sigma_max, 1e-12), "adjoint" (param: k_max),
        "dls" (param: damping) or "pinv" (param: relative rank tolerance)."""
        return _native.task_rates(self._m, state, str(frame), _arr(task_rate, "task_rate"),
                                  space, solver, None if param is None else float(param))

    # -- simulation ------------------------------------------------------------
    def simulate(self, state, duration, dt, law="passive", *, tau=None, q_target=None, kp=None,
                 kd=None, xi=None, gain=None, kind=None, frame=None, task_rate=None,
                 task_axes=None, space=None, solver=None, param=None, reach_target=None,
                 reach_law=None, gravity=(0.0, 0.0, 0.0), every=None, integrator=None,
                 rtol=None, atol=None):
        """Free-floating simulation from one state with the library's driver.

        Torque laws (dynamic simulation): "passive" (tau = 0), "constant"
        (``tau``), "pd" (kp (q_target - q) - kd qd). Rate laws (kinematic
        simulation, the momentum of ``state`` conserved, the base twist from
        eq. 7; gravity must be zero): "reactionless" (eq. 10, qd = P xi),
        "suppression" (eq. 11, qd = H^+ G dx_b, dx_b the base attitude
        ("attitude") or pose ("full") change from the start), "superposed"
        (eq. 12), with H the coupling ``kind`` and G = ``gain`` (a number,
        the diagonal or the matrix); "task" (eq. 17, ``space="angular"``, or
        eq. 16, "linear"): [H~_wm; J] qd = [0; task_rate] at ``frame``, the
        rate in world axes (``task_axes="world"``) or in the frame's axes
        ("frame"), solved by ``solver``/``param`` as in :meth:`task_rates`;
        "reach": ``frame`` to ``reach_target`` by ``reach_law`` ("gj",
        "fixed-base", "reactionless", "reactionless-orientation"; gain K =
        ``gain``), stopping at a joint limit or near a singular eq. 16/17
        system. The laws and their parameters are the library's one table
        (``spacearm simulate --controller``); a keyword the law does not use
        is a ValueError. Unset keywords take the library's defaults.

        integrator: "rk4" (default, step dt) or "dopri" (adaptive,
        ``rtol``/``atol``, default 1e-8/1e-10, samples every dt). Every ``every``-th step is recorded. Returns
        (t (T,), states {base_position, base_quaternion, q, base_velocity,
        base_angular_velocity, qd, tau (torque laws), momentum [P; L_O],
        energy (kinetic)} of (T, ...) arrays, summary {momentum_drift,
        energy_drift, max_attitude_deviation_rad, samples, duration_s, law,
        rns_dimension (eqs. 10-12)})."""
        return _native.simulate_free_floating(self._m, state, _sim_options(locals()))

    # -- STATE.json ----------------------------------------------------------
    def eval(self, state, derivatives=False):
        """``spacearm eval`` on a STATE.json dict: the same keys in and out
        (root (str: free, planar or fixed), nbase, nq, nv (int),
        base_v_names, joint_names, q_names, v_names (lists of str), com, H,
        c, rne, fd, momentum; with "frame" also
        frame_position, frame_rotation, J_b, J_m, GJ), numpy arrays for
        vectors and matrices; with ``derivatives=True`` also the keys of
        ``spacearm eval --derivatives`` (drne_dx, drne_dnu, dfd_dx,
        dfd_dnu, dfd_dtau, dmomentum_dx, dbase_twist_dx; with "frame" also
        dframe_pose_dx, dframe_twist_dx, dgj_qd_dx; docs/CONVENTIONS.md,
        Derivatives)."""
        if not isinstance(state, dict):
            raise ValueError("eval takes a dict of STATE.json keys")
        try:
            text = _json.dumps({str(k): _jsonable(v) for k, v in state.items()})
        except (TypeError, ValueError) as e:
            raise ValueError(f"state: {e}") from None
        out = _json.loads(_native.eval_json(self._m, text, derivatives))
        for key, value in out.items():
            if key in ("nbase", "nq", "nv"):
                out[key] = int(value)
            elif key not in _EVAL_NAMES:
                out[key] = _np.asarray(value, dtype=float)
        return out


# The eval keys that hold names, not numbers.
_EVAL_NAMES = ("root", "base_v_names", "joint_names", "q_names", "v_names", "frame")

_SIM_ARRAYS = ("tau", "q_target", "xi", "gain", "task_rate", "reach_target", "deflection")


def _sim_options(args):
    """The options dict of the native simulations from a simulate call's
    arguments: the keywords given (None dropped), arrays as float64."""
    o = {k: v for k, v in args.items() if k not in ("self", "state") and v is not None}
    for k in _SIM_ARRAYS:
        if k in o:
            o[k] = _arr(o[k], k)
    o["gravity"] = _vec3(o.get("gravity", (0.0, 0.0, 0.0)), "gravity")
    for k in ("duration", "dt"):
        o[k] = float(o[k])
    if o.get("start_on_command") is False:
        del o["start_on_command"]
    return o


class FlexibleBase:
    """A robot on a passive flexible base: the base is tied to its rest pose
    by a spring K_b and a damper D_b (6x6, rest frame, [x y z roll pitch
    yaw]) and deflects only in the directions of its mask (the
    ``robots/NAME.flex.toml`` files; ``spacearm simulate --flex``).

    Picklable (the model and the TOML text travel).
    """

    __slots__ = ("_f", "_model")

    def __init__(self, model, toml_text):
        """``model`` (a :class:`Model`) on the base described by the TOML
        text ``toml_text``; ModelError if it does not describe a valid base."""
        if not isinstance(model, Model):
            raise TypeError("FlexibleBase takes a spacearm.Model and the .flex.toml text")
        self._model = model
        self._f = _native.FlexibleBase(model._m, str(toml_text))

    @classmethod
    def from_toml(cls, model, path):
        """``model`` on the base of the ``.flex.toml`` file ``path``."""
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise ModelError(f"cannot read {path}: {e.strerror}") from None
        return cls(model, text)

    @classmethod
    def from_files(cls, urdf, flex_toml, **load_options):
        """The robot of the URDF file ``urdf`` (``load_options`` as
        :meth:`Model.from_urdf`) on the base of the file ``flex_toml``."""
        return cls.from_toml(Model.from_urdf(urdf, **load_options), flex_toml)

    def __reduce__(self):
        return (FlexibleBase, (self._model, self._f.toml))

    def __repr__(self):
        return repr(self._f)

    model = property(lambda self: self._model, doc="The robot (a :class:`Model`).")
    toml = property(lambda self: self._f.toml, doc="The .flex.toml text.")
    description = property(lambda self: self._f.description, doc="The file's description.")
    stiffness = property(lambda self: self._f.stiffness, doc="K_b (6, 6), rest frame.")
    damping = property(lambda self: self._f.damping, doc="D_b (6, 6), rest frame.")
    directions = property(lambda self: self._f.directions,
                          doc="The directions in which the base deflects (x y z roll pitch yaw).")

    def modes(self, state):
        """The base modes with the joints locked at the posture of ``state``
        (rest pose: the file's, or the state's base pose): {directions,
        modes [{omega_rad_s, frequency_hz, damping_ratio, shape}], damped
        [{real, imag, omega_n_rad_s, damping_ratio}]}."""
        return _json.loads(self._f.modes_json(state))

    def simulate(self, state, duration, dt, law="passive", *, tau=None, q_target=None, kp=None,
                 kd=None, xi=None, gain=None, kv=None, deflection=None, start_on_command=False,
                 gravity=(0.0, 0.0, 0.0), every=None, integrator=None, rtol=None, atol=None):
        """Simulation on the flexible base (full nonlinear dynamics and the
        spring-damper wrench) from one state, the base displaced from its
        rest pose (the file's, or the state's base pose) by ``deflection``
        (6, rest frame: x y z m, roll pitch yaw rotation vector rad).

        Torque laws: "passive" (tau = 0), "constant" (``tau``), "pd" (kp
        (q_target - q) - kd qd). The seed's base-motion laws with H = H_r
        (H_bm restricted to the deflecting directions, rest frame), tracked
        by the computed-torque inner loop (k_v = ``kv``, default 50 1/s), as ``spacearm
        simulate --flex``: "suppression" (eq. 11, qd = H_r^+ G dx_b),
        "reactionless" (eq. 10, qd = P zeta), "superposed" (eq. 12, qd =
        H_r^+ G dx_b + P zeta), zeta = xi + kp (q_target - q), q_target
        default the initial q, G = ``gain`` (a number, 6 diagonal entries
        or 6x6). start_on_command: the joints start at the commanded rates
        (no inner-loop transient).

        Returns (t (T,), states (as :meth:`Model.simulate`, plus deflection
        (T, 6), spring_energy and total_energy (T,)), summary {samples,
        duration_s, law, directions, peak_deflection (max |dx_b| over the
        deflecting directions), max_abs_deflection (6), initial_deflection,
        final_deflection, total_energy_initial, total_energy_final,
        rest_position, rest_quaternion, rns_dimension (eqs. 10-12)})."""
        return self._f.simulate(state, _sim_options(locals()))


def _jsonable(v):
    if isinstance(v, _np.ndarray):
        return v.tolist()
    if isinstance(v, (_np.floating, _np.integer)):
        return v.item()
    if isinstance(v, (list, tuple)):
        return [_jsonable(x) for x in v]
    return v


def _base_body(b):
    if b is None:
        return None
    if isinstance(b, (int, float)):
        return (float(b), None, None)
    mass, com, inertia = (tuple(b) + (None, None))[:3]
    com = None if com is None else _vec3(com, "base_body com")
    if inertia is not None:
        i = _np.asarray(inertia, dtype=float)
        if i.shape != (3, 3):
            raise ValueError("base_body inertia must be 3x3")
        inertia = [list(map(float, row)) for row in i]
    return (float(mass), com, inertia)


def sweep_header(model, metrics=False):
    """The header line of ``spacearm sweep``'s sweep.csv (no line end);
    ``metrics=True``: with the columns of ``--metrics``."""
    return _native.sweep_header(model._m, bool(metrics))


def sweep_rows(model, seed, first, last, frame=None, metrics=False):
    """The sweep.csv rows (text, one line per sample, each ending in a new
    line) of the random samples first..last-1 with ``seed``: exactly what
    ``spacearm sweep --seed SEED`` writes for them, so concatenated ranges
    reproduce its file byte for byte. ``metrics=True``: with the
    dynamic-singularity columns of ``--metrics``."""
    f = None if frame is None else str(frame)
    return _native.sweep_rows(model._m, int(seed), int(first), int(last), f, bool(metrics))


def ik(model, frame, target, *, q0=None, base_position=(0.0, 0.0, 0.0),
       base_quaternion=(1.0, 0.0, 0.0, 0.0), weights=None, max_iterations=None,
       tolerance=None, restarts=None, respect_limits=True):
    """Inverse kinematics of ``frame`` (``spacearm ik``): the joint angles
    that put it at the world ``target`` (x, y, z, or x, y, z, roll, pitch,
    yaw; m, rad) with the base pose held, from ``q0`` (default zero).
    ``weights``: 6 non-negative weights of the error components (position,
    then orientation about world x, y, z). ``max_iterations`` (per start),
    ``tolerance`` (m and rad) and ``restarts``: the library's defaults (100,
    1e-9, 300) when None. Returns a dict: ``q`` (numpy), ``converged``
    (always True), ``position_error`` (m), ``orientation_error`` (rad),
    ``iterations``, ``starts``. Without a converged answer it raises
    ``SpacearmError`` with the library's one-line message: ``target out of
    reach: ...`` when the target is provably beyond the chain (farther from
    the first moving joint than the sum of its link lengths and prismatic
    strokes), ``no solution found: ...`` (best residual in m and deg, the
    restarts used) when it is within that bound but no start converged."""
    r = _json.loads(_native.ik_json(
        model._m, str(frame), [float(x) for x in target],
        None if q0 is None else [float(x) for x in q0],
        [float(x) for x in base_position], [float(x) for x in base_quaternion],
        None if weights is None else [float(x) for x in weights],
        None if max_iterations is None else int(max_iterations),
        None if tolerance is None else float(tolerance),
        None if restarts is None else int(restarts), bool(respect_limits)))
    r["q"] = _np.asarray(r["q"], dtype=float)
    return r


def reach(model, frame, target, duration, *, law="gj", q=None, gain=None,
          sample_interval=0.05, rtol=1e-10, atol=1e-12):
    """A reach of ``frame`` on the free-floating base from ``q`` (at rest,
    zero momentum; base at the origin) to the world ``target``: the
    library's run specification with the ``reach`` law, the run that
    ``spacearm simulate --controller reach`` and ``Model.simulate(law="reach")``
    make (dopri, samples every ``sample_interval``, over ``duration``). ``law``
    (the ``reach_law``): "gj" (generalized Jacobian), "fixed-base" (target
    x, y, z or x, y, z, roll, pitch, yaw; a quintic line over ``duration``),
    "reactionless" (eq. 16, x, y, z) or "reactionless-orientation" (eq. 17,
    roll, pitch, yaw); ``gain`` K in 1/s (None: the library's default, 1).
    It stops at a joint limit and, for the reactionless laws, near a
    singular eq. 16/17 system. Returns a dict of numpy arrays ``t`` (T,),
    ``q`` (T, n), ``frame_position`` (T, 3), ``base_position``, ``base_rpy``
    (T, 3), ``sigma`` (T,: the σ_min of the run's summary), and
    ``max_base_attitude_deviation`` (rad) and ``report``: the library's
    reach result (as ``summary.json``'s ``reach`` of ``spacearm simulate``:
    ``final_hand_position`` m, ``initial_distance_m``,
    ``remaining_distance_m``, ``min_sigma``, ``reached``, ``stop_reason``)
    and ``time`` (s, the last sample)."""
    r = _json.loads(_native.reach_json(
        model._m, str(frame), [float(x) for x in target], float(duration), str(law),
        None if q is None else [float(x) for x in q],
        None if gain is None else float(gain),
        float(sample_interval), float(rtol), float(atol)))
    for k in ("t", "q", "frame_position", "base_position", "base_rpy", "sigma"):
        if k in r:
            r[k] = _np.asarray(r[k], dtype=float)
    return r


def plan(problem):
    """Solves the optimal motion plan of the problem file ``problem`` (TOML,
    the schema of ``spacearm plan``; its robot path relative to the file)
    with the library's planner, as ``spacearm plan`` does. Returns a dict:
    ``summary`` (the dict of ``summary.json``: ``converged``,
    ``iterations``, ``cost``, terminal errors, ``replayed``...) and numpy
    arrays ``t`` (N+1,), ``q``, ``qd`` (N+1, n; rad, rad/s),
    ``base_position`` (N+1, 3; m), ``base_quaternion`` (N+1, 4; w, x, y, z),
    ``controls`` (N, n; rad/s², rad/s or N m), ``replayed_q`` (N+1, n). A
    plan that does not converge is returned with
    ``summary["converged"]`` false."""
    import pathlib
    path = pathlib.Path(problem)
    r = _json.loads(_native.plan_json(path.read_text(), str(path.resolve().parent)))
    for k in ("t", "q", "qd", "base_position", "base_quaternion", "controls", "replayed_q"):
        r[k] = _np.asarray(r[k], dtype=float)
    return r


def ets7_run(model, rtol=1e-12, atol=1e-14):
    """The ETS-VII experiment (Path A by eq. 17, then Path B) on ``model``
    (robots/ets7.urdf or a perturbed copy): its summary dict, with
    ``q_final`` (rad), Path A's end posture."""
    return _json.loads(_native.ets7_run(model._m, rtol, atol))


def ets7_path_b(model, q_final, rtol=1e-12, atol=1e-14):
    """Path B alone (joint 4 first, then the joint-space line to q_final,
    rad) from the stand-by posture: its summary dict (degrees), e.g.
    ``max_attitude_deviation_deg``."""
    return _json.loads(_native.ets7_path_b(
        model._m, [float(x) for x in q_final], rtol, atol))
