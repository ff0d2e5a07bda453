"""SpaceDyn names for spacearm functions, so a SpaceDyn script ports call by
call. They take spacearm's arguments (a Model, a State, named frames) and
return SpaceDyn's quantity.

==========  ==========================  =================================================
SpaceDyn    spacearm                    differences
==========  ==========================  =================================================
calc_hh     Model.crba                  no global LP/SV structures: the Model and the
                                        State are arguments. The base reference point is
                                        the base link *origin* r_b (SpaceDyn: the base
                                        centroid R0); the two agree when the base link's
                                        centre of mass is at its origin, else the base
                                        rows/columns differ by the shift r_b -> R0.
r_ne        Model.rnea                  returns [F_b; T_b; tau]; T_b is about r_b (see
                                        above). Gravity is an argument (SpaceDyn: the
                                        global Gravity). Fe/Te become
                                        ``wrenches={frame: (force, torque)}`` at named
                                        frames (world frame), not per-link arrays.
f_dyn       Model.aba                   O(n) articulated-body algorithm, not the
                                        H^-1 (tau - c) of SpaceDyn (same result). No
                                        base actuation F0/T0 argument: give a wrench at
                                        the base link's frame instead.
calc_gj     Model.generalized_jacobian  the end point is a named frame (SpaceDyn: the
                                        end-point number num_e and the joints list).
calc_je     Model.frame_jacobian[1]     J_m (6, n) with zero columns for the joints off
                                        the path (SpaceDyn: only the path's joints).
f_kin_e     Model.frame_pose            returns (position, rotation world-from-frame);
                                        SpaceDyn returns (POS_e, ORI_e) of end point
                                        num_e.
==========  ==========================  =================================================

Everywhere: velocities are world-frame, nu = [v_b; w_b; qd] as in SpaceDyn;
attitudes are world-from-body rotations (State.base_rotation, or a
quaternion [w, x, y, z]); matrices are numpy arrays; a batch of states gives
a leading N.
"""

_ZERO = (0.0, 0.0, 0.0)


def calc_hh(model, state):
    """SpaceDyn's calc_hh: H (6 + n, 6 + n) = Model.crba."""
    return model.crba(state)


def r_ne(model, state, acceleration, gravity=_ZERO, wrenches=None):
    """SpaceDyn's r_ne: [F_b; T_b; tau] (6 + n) = Model.rnea."""
    return model.rnea(state, acceleration, gravity, wrenches)


def f_dyn(model, state, tau, gravity=_ZERO, wrenches=None):
    """SpaceDyn's f_dyn: [dv_b; dw_b; qdd] (6 + n) = Model.aba."""
    return model.aba(state, tau, gravity, wrenches)


def calc_gj(model, state, frame):
    """SpaceDyn's calc_gj: the generalized Jacobian (6, n) of ``frame``."""
    return model.generalized_jacobian(state, frame)


def calc_je(model, state, frame):
    """SpaceDyn's calc_je: J_m (6, n) of ``frame``."""
    return model.frame_jacobian(state, frame)[1]


def f_kin_e(model, state, frame):
    """SpaceDyn's f_kin_e: (position (3,), rotation (3, 3)) of ``frame``."""
    return model.frame_pose(state, frame)
