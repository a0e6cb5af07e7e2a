"""The two quadrotor plants, the SDC factorisations and the quaternion helpers.

States follow models/quadrotor/state_layout.hpp; QUATERNION_STATE and
EULER_STATE give each block as a slice (x[QUATERNION_STATE["quaternion"]]).
parameters: None for the paper's Section 7.1 values, or a dict with the
scenario file's plant keys (mass_kg, gravity_m_per_s2, drag_kg_per_s,
inertia_kg_m2).
"""

from . import _qsddre

_core = _qsddre.plant

QUATERNION_STATE = _core.QUATERNION_STATE
EULER_STATE = _core.EULER_STATE
state_names = _core.state_names



def rhs(plant, x, thrust_n, torque_nm, parameters=None):
    """x' of the "quaternion" (Eq. 9) or "euler" plant under input (T_B, tau_B)."""
    return _core.rhs(plant, x, float(thrust_n), torque_nm, parameters)


def zoh_step(plant, x, thrust_n, torque_nm, dt_s, integrator="rk4", max_step_s=1e-3, parameters=None):
    """The state after dt_s with the input held (zero-order hold), as the closed loop steps."""
    return _core.zoh_step(plant, x, float(thrust_n), torque_nm, float(dt_s), integrator, float(max_step_s), parameters)


def translation_sdc(x, parameters=None):
    """(A_t, B_t) of Section 6 at the 13-state x."""
    return _core.translation_sdc(x, parameters)


def orientation_sdc(x, parameters=None):
    """(A_o, B_o) of Section 6 at the 13-state x."""
    return _core.orientation_sdc(x, parameters)


translation_subsystem_state = _core.translation_subsystem_state
orientation_subsystem_state = _core.orientation_subsystem_state
quaternion_product = _core.quaternion_product
quaternion_product_matrix = _core.quaternion_product_matrix
quaternion_conjugate = _core.quaternion_conjugate
rotation_matrix = _core.rotation_matrix
quaternion_from_euler = _core.quaternion_from_euler
euler_from_quaternion = _core.euler_from_quaternion
quaternion_from_axis_angle = _core.quaternion_from_axis_angle
normalized_quaternion = _core.normalized_quaternion
