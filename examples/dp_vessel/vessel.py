"""DPVessel: a 3-DOF dynamic-positioning vessel with its DP controller, as a pythonfmu FMU.

Written the way vessel models outside this project are: a Fossen-style horizontal-plane model in a
flat local NED frame, outputs north/east [m] and yaw [rad] only (no velocity, no roll/pitch), meant
to run at 25 Hz.

* Low-frequency motion: (M_RB + M_A) nu_dot + D nu = tau, eta_dot = R(yaw) nu, with
  eta = (north, east, yaw) and nu = (surge u, sway v, yaw rate r) in the body frame (forward,
  starboard, down); M_A added mass, D linear damping (the Coriolis terms are left out, as in
  station-keeping models at low speed). Integrated with RK4 at the communication step.
* Environment: a constant mean load in NED (`env.force_north`, `env.force_east`, `env.moment`:
  wind, current and wave drift together), which the controller's integral action cancels; it
  ramps in with the waves.
* First-order wave motion: a sum of seeded sinusoids (periods 6-12 s) added to the low-frequency
  position and yaw at the outputs, as wave-frequency models superpose it, ramped in over
  `waves.ramp_time` so that the outputs start at the origin.
* DP controller: a PID in the body frame on the measured position it is fed through the inputs
  `measured.north`, `measured.east`, `measured.yaw` (the true position or the INS's nav.x, nav.y,
  nav.yaw: the two differ only by a connection). The velocity it needs is the derivative of the
  measured position through a first-order low-pass (`control.filter_time`), which also removes most
  of the wave motion; the set-point velocity is fed forward through the damping. The set point
  holds (0, 0, heading 0) for `dp.hold_time`, then moves at
  `dp.speed` along a square of side `dp.leg` [m] (N, E, S, W legs), and holds each corner for
  `dp.corner_hold` [s]. Thrust is limited per axis (`thrust.max_force`, `thrust.max_moment`).

Build: `.venv/bin/pythonfmu build -f examples/dp_vessel/vessel.py -d examples/dp_vessel/build`
(examples/dp_vessel/run.py and tests/python/test_dp_vessel.py do this themselves).
"""

from __future__ import annotations

import math

from pythonfmu import (Boolean, DefaultExperiment, Fmi2Causality, Fmi2Initial, Fmi2Slave,
                       Fmi2Variability, Integer, Real)


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


class DPVessel(Fmi2Slave):
    author = "drins examples"
    description = ("3-DOF DP vessel (mass, added mass, linear damping, first-order wave motion) "
                   "with a PID DP controller: station keeping, then waypoints; outputs north, "
                   "east [m], yaw [rad] in a flat local NED frame")
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=3600.0, step_size=0.04)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        # vessel (a ~76 m supply vessel)
        self.mass = 6.0e6
        self.inertia = 2.2e9
        self.added_mass_surge = 0.6e6
        self.added_mass_sway = 4.8e6
        self.added_inertia = 1.1e9
        self.damping_surge = 6.6e4
        self.damping_sway = 2.2e5
        self.damping_yaw = 1.1e8
        # mean environmental load (wind, current, wave drift) in NED
        self.env_force_north = 4.0e4   # N
        self.env_force_east = -3.0e4   # N
        self.env_moment = 1.0e6        # N m
        # waves
        self.wave_amplitude = 0.3     # m, per sinusoid, north and east
        self.wave_yaw_amplitude = 0.005  # rad, per sinusoid
        self.wave_seed = 1
        self.wave_ramp = 30.0          # s
        self.waves = True
        # controller
        self.bandwidth = 0.06         # rad/s, closed-loop natural frequency
        self.damping_ratio = 0.9
        self.integral_time = 100.0     # s
        self.filter_time = 5.0         # s
        self.max_force = 6.0e5         # N
        self.max_moment = 5.0e7        # N m
        self.hold_time = 600.0         # s
        self.leg = 100.0               # m
        self.speed = 0.5               # m/s
        self.corner_hold = 300.0       # s
        # inputs
        self.measured_north = 0.0
        self.measured_east = 0.0
        self.measured_yaw = 0.0
        # outputs
        self.north = 0.0
        self.east = 0.0
        self.yaw = 0.0
        self.lf_north = 0.0
        self.lf_east = 0.0
        self.lf_yaw = 0.0
        self.setpoint_north = 0.0
        self.setpoint_east = 0.0
        self.setpoint_yaw = 0.0
        self.surge = 0.0
        self.sway = 0.0
        self.yaw_rate = 0.0

        par = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        for name, attr, desc in [
            ("vessel.mass", "mass", "rigid-body mass [kg]"),
            ("vessel.inertia", "inertia", "yaw moment of inertia [kg m2]"),
            ("vessel.added_mass_surge", "added_mass_surge", "added mass in surge [kg]"),
            ("vessel.added_mass_sway", "added_mass_sway", "added mass in sway [kg]"),
            ("vessel.added_inertia", "added_inertia", "added yaw inertia [kg m2]"),
            ("vessel.damping_surge", "damping_surge", "linear damping in surge [N s/m]"),
            ("vessel.damping_sway", "damping_sway", "linear damping in sway [N s/m]"),
            ("vessel.damping_yaw", "damping_yaw", "linear damping in yaw [N m s/rad]"),
            ("env.force_north", "env_force_north", "mean environmental force, north [N]"),
            ("env.force_east", "env_force_east", "mean environmental force, east [N]"),
            ("env.moment", "env_moment", "mean environmental yaw moment [N m]"),
            ("waves.amplitude", "wave_amplitude", "first-order wave motion per sinusoid [m]"),
            ("waves.yaw_amplitude", "wave_yaw_amplitude", "wave yaw per sinusoid [rad]"),
            ("waves.ramp_time", "wave_ramp", "the wave motion ramps in over this time [s]"),
            ("control.bandwidth", "bandwidth", "closed-loop natural frequency [rad/s]"),
            ("control.damping_ratio", "damping_ratio", "closed-loop damping ratio"),
            ("control.integral_time", "integral_time", "integral time [s]"),
            ("control.filter_time", "filter_time", "low-pass time of the measured position [s]"),
            ("thrust.max_force", "max_force", "thrust limit per horizontal axis [N]"),
            ("thrust.max_moment", "max_moment", "yaw moment limit [N m]"),
            ("dp.hold_time", "hold_time", "station keeping at the origin before the waypoints [s]"),
            ("dp.leg", "leg", "side of the waypoint square [m]"),
            ("dp.speed", "speed", "set-point speed between waypoints [m/s]"),
            ("dp.corner_hold", "corner_hold", "hold at each waypoint [s]"),
        ]:
            self.register_variable(Real(name, **par, description=desc, getter=self._get(attr),
                                        setter=self._set(attr)))
        self.register_variable(Integer("waves.seed", **par, description="wave phases seed",
                                       getter=self._get("wave_seed"),
                                       setter=self._set("wave_seed")))
        self.register_variable(Boolean("waves.enabled", **par, description="first-order waves on",
                                       getter=self._get("waves"), setter=self._set("waves")))
        for name, attr, desc in [
            ("measured.north", "measured_north", "measured north the controller is fed [m]"),
            ("measured.east", "measured_east", "measured east the controller is fed [m]"),
            ("measured.yaw", "measured_yaw", "measured yaw the controller is fed [rad]"),
        ]:
            self.register_variable(Real(name, causality=Fmi2Causality.input, description=desc,
                                        getter=self._get(attr), setter=self._set(attr)))
        for name, attr, desc in [
            ("north", "north", "north of the vessel, flat local NED [m]"),
            ("east", "east", "east of the vessel, flat local NED [m]"),
            ("yaw", "yaw", "yaw, clockwise from north [rad]"),
            ("lf.north", "lf_north", "low-frequency north (no wave motion) [m]"),
            ("lf.east", "lf_east", "low-frequency east [m]"),
            ("lf.yaw", "lf_yaw", "low-frequency yaw [rad]"),
            ("setpoint.north", "setpoint_north", "DP set point north [m]"),
            ("setpoint.east", "setpoint_east", "DP set point east [m]"),
            ("setpoint.yaw", "setpoint_yaw", "DP set point yaw [rad]"),
            ("surge", "surge", "surge velocity [m/s]"),
            ("sway", "sway", "sway velocity [m/s]"),
            ("yaw_rate", "yaw_rate", "yaw rate [rad/s]"),
        ]:
            # initial = exact: the outputs start at the origin, at rest (waves and load ramp in)
            self.register_variable(Real(name, causality=Fmi2Causality.output,
                                        initial=Fmi2Initial.exact, description=desc,
                                        getter=self._get(attr)))
        self._state = None

    def _get(self, attr):
        return lambda: getattr(self, attr)

    def _set(self, attr):
        return lambda v: setattr(self, attr, v)

    # -- model ---------------------------------------------------------------------------------
    def exit_initialization_mode(self):
        import random
        rng = random.Random(int(self.wave_seed))
        self._waves = [(2.0 * math.pi / rng.uniform(6.0, 12.0), rng.uniform(0, 2 * math.pi),
                        rng.uniform(0, 2 * math.pi), rng.uniform(0, 2 * math.pi))
                       for _ in range(4)]
        self._m = (self.mass + self.added_mass_surge, self.mass + self.added_mass_sway,
                   self.inertia + self.added_inertia)
        self._d = (self.damping_surge, self.damping_sway, self.damping_yaw)
        w, z = self.bandwidth, self.damping_ratio
        self._kp = tuple(m * w * w for m in self._m)
        self._kd = tuple(max(2.0 * z * w * m - d, 0.0) for m, d in zip(self._m, self._d))
        self._ki = tuple(k / self.integral_time for k in self._kp)
        # eta (N, E, yaw), nu (u, v, r), integral of the body error, filtered measurement
        self._eta = [self.lf_north, self.lf_east, self.lf_yaw]
        self._nu = [0.0, 0.0, 0.0]
        self._int = [0.0, 0.0, 0.0]
        self._filt = None
        self._filt_rate = [0.0, 0.0, 0.0]
        self._ramp = 0.0
        self._outputs(0.0)

    def _setpoint(self, t: float) -> tuple[float, float, float]:
        corners = [(0.0, 0.0), (self.leg, 0.0), (self.leg, self.leg), (0.0, self.leg), (0.0, 0.0)]
        s = t - self.hold_time
        if s <= 0.0:
            return 0.0, 0.0, 0.0
        travel = self.leg / self.speed
        for (n0, e0), (n1, e1) in zip(corners, corners[1:]):
            if s < travel:
                f = s / travel
                return n0 + f * (n1 - n0), e0 + f * (e1 - e0), 0.0
            s -= travel
            if s < self.corner_hold:
                return n1, e1, 0.0
            s -= self.corner_hold
        return 0.0, 0.0, 0.0

    def _ramp_at(self, t: float) -> float:
        """Waves and load ramp in over waves.ramp_time: the vessel starts at rest at the origin,
        where the INS is initialized."""
        if t >= self.wave_ramp:
            return 1.0
        return 0.5 * (1.0 - math.cos(math.pi * t / self.wave_ramp))

    def _wave(self, t: float) -> tuple[float, float, float]:
        if not self.waves:
            return 0.0, 0.0, 0.0
        k = self._ramp_at(t)
        n = k * sum(self.wave_amplitude * math.sin(w * t + a) for w, a, _, _ in self._waves)
        e = k * sum(self.wave_amplitude * math.sin(w * t + b) for w, _, b, _ in self._waves)
        y = k * sum(self.wave_yaw_amplitude * math.sin(w * t + c) for w, _, _, c in self._waves)
        return n, e, y

    def _outputs(self, t: float):
        wn, we, wy = self._wave(t)
        self.lf_north, self.lf_east, self.lf_yaw = self._eta
        self.north = self._eta[0] + wn
        self.east = self._eta[1] + we
        self.yaw = _wrap(self._eta[2] + wy)
        self.surge, self.sway, self.yaw_rate = self._nu
        self.setpoint_north, self.setpoint_east, self.setpoint_yaw = self._setpoint(t)

    def _rhs(self, eta, nu, tau):
        c, s = math.cos(eta[2]), math.sin(eta[2])
        deta = (c * nu[0] - s * nu[1], s * nu[0] + c * nu[1], nu[2])
        k = self._ramp
        fn, fe = k * self.env_force_north, k * self.env_force_east
        env = (c * fn + s * fe, -s * fn + c * fe, k * self.env_moment)  # into the body frame
        dnu = tuple((tau[i] + env[i] - self._d[i] * nu[i]) / self._m[i] for i in range(3))
        return deta, dnu

    def do_step(self, current_time: float, step_size: float) -> bool:
        meas = (self.measured_north, self.measured_east, self.measured_yaw)
        # low-pass the measurement and differentiate it (first-order filter, exact discretization)
        if self._filt is None:
            self._filt = list(meas)
        a = 1.0 - math.exp(-step_size / self.filter_time)
        for i in range(3):
            d = meas[i] - self._filt[i]
            if i == 2:
                d = _wrap(d)
            self._filt[i] += a * d
            self._filt_rate[i] = d / self.filter_time
        sn, se, sy = self._setpoint(current_time)
        # set-point velocity (the reference the controller feeds forward through the damping)
        n1, e1, y1 = self._setpoint(current_time + step_size)
        vn, ve, vy = (n1 - sn) / step_size, (e1 - se) / step_size, _wrap(y1 - sy) / step_size
        yaw = self._filt[2]
        c, s = math.cos(yaw), math.sin(yaw)
        en, ee, ey = self._filt[0] - sn, self._filt[1] - se, _wrap(yaw - sy)
        err = (c * en + s * ee, -s * en + c * ee, ey)  # body frame
        rn, re, ry = self._filt_rate[0] - vn, self._filt_rate[1] - ve, self._filt_rate[2] - vy
        rate = (c * rn + s * re, -s * rn + c * re, ry)
        ref = (c * vn + s * ve, -s * vn + c * ve, vy)
        tau = []
        for i in range(3):
            self._int[i] += err[i] * step_size
            u = self._d[i] * ref[i] - (self._kp[i] * err[i] + self._kd[i] * rate[i]
                                       + self._ki[i] * self._int[i])
            lim = self.max_moment if i == 2 else self.max_force
            if abs(u) > lim:  # anti-windup: stop integrating while saturated
                self._int[i] -= err[i] * step_size
                u = math.copysign(lim, u)
            tau.append(u)
        # RK4 of the low-frequency model with tau and the load held over the step
        self._ramp = self._ramp_at(current_time + 0.5 * step_size)
        h = step_size
        eta, nu = self._eta, self._nu
        k1 = self._rhs(eta, nu, tau)
        e2 = [eta[i] + 0.5 * h * k1[0][i] for i in range(3)]
        n2 = [nu[i] + 0.5 * h * k1[1][i] for i in range(3)]
        k2 = self._rhs(e2, n2, tau)
        e3 = [eta[i] + 0.5 * h * k2[0][i] for i in range(3)]
        n3 = [nu[i] + 0.5 * h * k2[1][i] for i in range(3)]
        k3 = self._rhs(e3, n3, tau)
        e4 = [eta[i] + h * k3[0][i] for i in range(3)]
        n4 = [nu[i] + h * k3[1][i] for i in range(3)]
        k4 = self._rhs(e4, n4, tau)
        self._eta = [eta[i] + h / 6 * (k1[0][i] + 2 * k2[0][i] + 2 * k3[0][i] + k4[0][i])
                     for i in range(3)]
        self._nu = [nu[i] + h / 6 * (k1[1][i] + 2 * k2[1][i] + 2 * k3[1][i] + k4[1][i])
                    for i in range(3)]
        self._outputs(current_time + step_size)
        return True
