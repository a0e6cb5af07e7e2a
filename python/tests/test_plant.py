"""qsddre.plant: right-hand sides against physics the test writes down
(hover equilibrium, free fall, rigid-body rotation), the SDC factorisations
against the right-hand side they factor, the quaternion identities of
Section 2, the state layout, and the input checks."""

import numpy as np
import pytest

import qsddre
from qsddre import plant

PAPER = {"mass_kg": 0.468, "gravity_m_per_s2": 9.81, "drag_kg_per_s": [0.25] * 3,
         "inertia_kg_m2": [4.856e-3, 4.856e-3, 8.801e-3]}


def test_layout_matches_state_names():
    for layout, name in ((plant.QUATERNION_STATE, "quaternion"), (plant.EULER_STATE, "euler")):
        names = plant.state_names(name)
        assert len(names) == layout["size"]
        assert names[layout["position_m"]] == ["x_m", "y_m", "z_m"]
        assert all(n.startswith("v") for n in names[layout["velocity_m_per_s"]])


def test_hover_is_an_equilibrium(hover_state):
    thrust = PAPER["mass_kg"] * PAPER["gravity_m_per_s2"]
    np.testing.assert_array_equal(plant.rhs("quaternion", hover_state, thrust, [0, 0, 0]), np.zeros(13))
    np.testing.assert_array_equal(plant.rhs("euler", np.zeros(12), thrust, [0, 0, 0]), np.zeros(12))


def test_quaternion_and_euler_plants_agree(tilted_state):
    # Same dynamics in two attitude representations (models/quadrotor/euler_plant.hpp).
    x_euler = np.concatenate([tilted_state[0:3], plant.euler_from_quaternion(tilted_state[3:7]),
                              tilted_state[7:13]])
    dq = plant.rhs("quaternion", tilted_state, 5.0, [0.01, -0.02, 0.003])
    de = plant.rhs("euler", x_euler, 5.0, [0.01, -0.02, 0.003])
    np.testing.assert_allclose(dq[7:13], de[6:12], rtol=1e-13, atol=1e-13)  # rounding of two R(q) paths
    np.testing.assert_array_equal(dq[0:3], de[0:3])


def test_zoh_step_free_fall_is_exact_for_rk4(hover_state):
    # No thrust, no drag: z = -g t^2 / 2, a quadratic that RK4 integrates exactly.
    params = dict(PAPER, drag_kg_per_s=[0, 0, 0])
    x = plant.zoh_step("quaternion", hover_state, 0.0, [0, 0, 0], 0.25, parameters=params)
    assert x[2] == pytest.approx(-0.5 * 9.81 * 0.25**2, rel=1e-15)  # exact up to rounding
    assert x[9] == pytest.approx(-9.81 * 0.25, rel=1e-15)


def test_zoh_step_matches_cvode_on_a_torque_step(hover_state):
    rk4 = plant.zoh_step("quaternion", hover_state, 4.6, [1e-3, -2e-3, 5e-4], 0.05, "rk4", 1e-4)
    cvode = plant.zoh_step("quaternion", hover_state, 4.6, [1e-3, -2e-3, 5e-4], 0.05, "cvode", 0.0)
    np.testing.assert_allclose(rk4, cvode, atol=1e-7)  # CVODE at its default rtol 1e-8 against RK4 at h=1e-4


def test_sdc_factorisations_reproduce_the_subsystem_dynamics(tilted_state):
    thrust = 5.2
    A_t, B_t = plant.translation_sdc(tilted_state)
    x_t = plant.translation_subsystem_state(tilted_state)
    R3 = plant.rotation_matrix(tilted_state[3:7])[:, 2]
    u_t = R3 * thrust / PAPER["mass_kg"] - np.array([0, 0, 9.81])
    full = plant.rhs("quaternion", tilted_state, thrust, [0, 0, 0])
    # HoverIdentity + Acceleration (the defaults) factor Eqs. (7), (9) exactly.
    np.testing.assert_allclose(A_t @ x_t + B_t @ u_t, np.concatenate([full[0:3], full[7:10]]), rtol=1e-14, atol=1e-14)
    A_o, B_o = plant.orientation_sdc(tilted_state)
    assert A_o.shape == (6, 6) and B_o.shape == (6, 3)
    torque = np.array([0.01, -0.02, 0.003])
    x_o = plant.orientation_subsystem_state(tilted_state)
    rates = plant.rhs("quaternion", tilted_state, thrust, torque)[10:13]
    # The rate rows are exact (Gyroscopic block); the kinematic rows carry the
    # paper's dropped 1/2 (QuaternionRateFactor::Paper): compare rates only.
    np.testing.assert_allclose((A_o @ x_o + B_o @ torque)[3:6], rates, rtol=1e-13, atol=1e-13)


def test_quaternion_identities():
    q = plant.quaternion_from_euler([0.3, -0.2, 0.5])
    np.testing.assert_allclose(plant.quaternion_product(q, plant.quaternion_conjugate(q)), [1, 0, 0, 0], atol=1e-16)
    np.testing.assert_allclose(plant.euler_from_quaternion(q), [0.3, -0.2, 0.5], rtol=1e-14)
    R = plant.rotation_matrix(q)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-15)
    p = plant.quaternion_from_axis_angle([0, 0, 2.0], np.pi / 2)
    np.testing.assert_allclose(p, [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)], atol=1e-16)
    np.testing.assert_allclose(plant.quaternion_product_matrix(q) @ p, plant.quaternion_product(q, p), atol=1e-16)
    np.testing.assert_allclose(plant.normalized_quaternion([2, 0, 0, 0]), [1, 0, 0, 0])


def test_bad_plant_input_is_named(hover_state):
    with pytest.raises(qsddre.ArrayError, match=r"^x: has 12 entries, must have 13 \(13 = the quaternion plant's state\)$"):
        plant.rhs("quaternion", np.zeros(12), 1.0, [0, 0, 0])
    bad = hover_state.copy()
    bad[4] = np.nan
    with pytest.raises(qsddre.ArrayError, match=r"^x: entry 4 is nan \(must be finite\)$"):
        plant.rhs("quaternion", bad, 1.0, [0, 0, 0])
    with pytest.raises(qsddre.ArrayError, match=r"^thrust_n: entry 0 is inf"):
        plant.rhs("quaternion", hover_state, np.inf, [0, 0, 0])
    with pytest.raises(ValueError, match=r"^plant: unknown plant 'bicycle'; valid choices: euler, quaternion$"):
        plant.rhs("bicycle", hover_state, 1.0, [0, 0, 0])
    with pytest.raises(ValueError, match=r"^parameters: mass_kg"):
        plant.rhs("quaternion", hover_state, 1.0, [0, 0, 0], parameters={"mass_kg": -1.0})
    with pytest.raises(ValueError, match=r"^parameters: unknown key 'mass'"):
        plant.rhs("quaternion", hover_state, 1.0, [0, 0, 0], parameters={"mass": 1.0})
    gimbal = np.zeros(12)
    gimbal[4] = np.pi / 2
    with pytest.raises(ValueError, match=r"^x: .*cos\(pitch\)"):
        plant.rhs("euler", gimbal, 1.0, [0, 0, 0])
    with pytest.raises(qsddre.UnknownNameError, match=r"valid choices: "):
        plant.zoh_step("quaternion", hover_state, 1.0, [0, 0, 0], 0.01, integrator="euler")
    with pytest.raises(ValueError, match=r"axis"):
        plant.quaternion_from_axis_angle([0, 0, 0], 1.0)
