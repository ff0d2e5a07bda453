"""spacearm.State: a floating-base state, or a batch of them."""

import numpy as np

_FIELDS = ("base_position", "attitude", "q", "base_velocity", "base_angular_velocity", "qd")


class State:
    """Position and velocity of a floating-base system (world frame).

    q: joint configuration (n_q,) — or (N, n_q) for a batch of N states
    (each joint's coordinates in tree order; a floating joint's position
    then unit quaternion [w, x, y, z], a spherical joint's quaternion).
    qd: joint velocities (n_v,) (default zero, of q's length: give it for
    a model whose n_v differs from n_q, ``Model.zero_state`` does).
    base_position: r_b, world position of the base origin (3,) (default 0).
    base_rotation: A_b, world-from-base rotation (3, 3), or
    base_quaternion: [w, x, y, z] (4,) (normalized) — at most one of the two
    (default identity).
    base_velocity: v_b (3,); base_angular_velocity: w_b (3,) (default 0).

    Any argument may have the leading N; the others are broadcast to it.
    The arrays are kept as float64, C-contiguous; the checks (finite
    numbers, a rotation matrix, a non-zero quaternion, lengths against the
    model) happen in each call.
    """

    __slots__ = _FIELDS + ("_n_states",)

    def __init__(self, q, qd=None, *, base_position=None, base_rotation=None,
                 base_quaternion=None, base_velocity=None, base_angular_velocity=None):
        if base_rotation is not None and base_quaternion is not None:
            raise ValueError("`base_rotation` and `base_quaternion` both given: give one attitude")
        q = _array("q", q)
        if q.ndim not in (1, 2):
            raise ValueError(f"`q` has shape {q.shape}: expected (n,) or (N, n)")
        n = q.shape[-1]
        nv = n if qd is None else _array("qd", qd).shape[-1]
        if base_rotation is not None:
            att, item = _array("base_rotation", base_rotation), (3, 3)
        elif base_quaternion is not None:
            att, item = _array("base_quaternion", base_quaternion), (4,)
        else:
            att, item = np.array([1.0, 0.0, 0.0, 0.0]), (4,)
        given = {
            "base_position": (base_position, (3,)),
            "attitude": (att, item),
            "q": (q, (n,)),
            "base_velocity": (base_velocity, (3,)),
            "base_angular_velocity": (base_angular_velocity, (3,)),
            "qd": (qd, (nv,)),
        }
        arrays, lead = {}, None
        for name, (value, shape) in given.items():
            a = np.zeros(shape) if value is None else _array(name, value)
            if a.shape == shape:
                pass
            elif a.ndim == len(shape) + 1 and a.shape[1:] == shape:
                if lead is not None and a.shape[0] != lead:
                    raise ValueError(
                        f"`{name}` has {a.shape[0]} states, another argument has {lead}")
                lead = a.shape[0]
            else:
                label = {"attitude": "base_rotation" if item == (3, 3) else "base_quaternion"}
                raise ValueError(
                    f"`{label.get(name, name)}` has shape {a.shape}, expected {shape} "
                    f"or (N,) + {shape}")
            arrays[name] = a
        for name, a in arrays.items():
            if lead is not None and a.ndim == len(given[name][1]):
                a = np.broadcast_to(a, (lead,) + a.shape)
            object.__setattr__(self, name, np.ascontiguousarray(a, dtype=np.float64))
        object.__setattr__(self, "_n_states", lead)

    @classmethod
    def zero(cls, model, n_states=None):
        """The base at the origin, identity attitude, at rest, q the neutral
        configuration (zeros, identity joint quaternions)."""
        q = np.asarray(model.neutral_configuration, dtype=np.float64)
        qd = np.zeros(model.nv)
        if n_states is not None:
            q = np.tile(q, (int(n_states), 1))
            qd = np.zeros((int(n_states), model.nv))
        return cls(q, qd)

    @property
    def batched(self):
        """Whether this is a batch (arrays with a leading N)."""
        return self._n_states is not None

    def __len__(self):
        if self._n_states is None:
            raise TypeError("a single State has no len(); State.batched is False")
        return self._n_states

    def __getitem__(self, k):
        """State k of a batch (or a sub-batch for a slice)."""
        if self._n_states is None:
            raise TypeError("a single State cannot be indexed")
        att = self.attitude[k]
        kw = {"base_rotation": att} if att.shape[-1] == 3 else {"base_quaternion": att}
        return State(self.q[k], self.qd[k], base_position=self.base_position[k],
                     base_velocity=self.base_velocity[k],
                     base_angular_velocity=self.base_angular_velocity[k], **kw)

    @property
    def base_quaternion(self):
        """Q_b = [w, x, y, z] if the attitude was given so, else None."""
        return self.attitude if self.attitude.shape[-1] == 4 else None

    @property
    def base_rotation(self):
        """A_b (3, 3), world-from-base (from the quaternion if given so)."""
        if self.attitude.shape[-1] == 3:
            return self.attitude
        q = self.attitude / np.linalg.norm(self.attitude, axis=-1, keepdims=True)
        w, x, y, z = np.moveaxis(q, -1, 0)
        r = np.stack([
            1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
        ], axis=-1)
        return r.reshape(q.shape[:-1] + (3, 3))

    @property
    def nu(self):
        """nu = [v_b; w_b; qd] (6 + n)."""
        return np.concatenate([self.base_velocity, self.base_angular_velocity, self.qd], axis=-1)

    def __repr__(self):
        what = "one state" if self._n_states is None else f"{self._n_states} states"
        return f"State({what}, n={self.q.shape[-1]})"


def _array(name, value):
    try:
        return np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise ValueError(f"`{name}` is not an array of numbers: {e}") from None
