"""Control: the WHILL C2 as a unicycle, Algorithm 1's two PIDs, and Ziegler-Nichols tuning with
python-control (paper Sec. III-A, Fig. 5, Algorithm 1; notebook 04).

- [ipclab.control.whill][]: the WHILL Model C2's numbers and its wheel and joystick maps;
- [ipclab.control.vehicle][]: the exact unicycle step and the linear plants of both loops;
- [ipclab.control.pid][]: both PID forms (the reference code's window PID and the standard one), the gain
  presets, Algorithm 1's PID branch (waypoints to steering and throttle), and
  [controllers][ipclab.control.gains.controllers], the one resolver of a gains option;
- [ipclab.control.transfer][]: PIDs as transfer functions and the loops they close, with margins;
- [ipclab.control.tuning][]: Ziegler-Nichols, closed loop (ultimate gain) and open loop (reaction curve);
- [ipclab.control.gains][]: those rules applied to the WHILL's sampled loops, beside the published gains;
- [ipclab.control.tracking][]: the WHILL following a route with Algorithm 1's PIDs, per gain set;
- [ipclab.control.steering_loop][]: the steering loop the PID branch closes, identified and analysed
  (margins, its weave as a mode or a limit cycle) and a PD designed for its margins (notebook 12).
"""

from ipclab._lazy import lazy_face

# name -> the module of this package that defines it (loaded on first use, PEP 562)
__getattr__, __dir__, __all__ = lazy_face(__name__, {
    "controllers": "gains", "designed_steering": "gains", "gain_names": "gains", "tuned_steering": "gains",
    "whill_gain_table": "gains",
    "whill_ultimate_gains": "gains", "whill_zn_gains": "gains",
    "GAIN_PRESETS": "pid", "make_controllers": "pid", "REFERENCE_STEER_SCALE": "pid", "StandardPID": "pid",
    "waypoints_to_control": "pid", "WindowPID": "pid",
    "DesignChoice": "steering_loop", "design_steering_pd": "steering_loop",
    "identify_steering_plant": "steering_loop", "identify_waypoint_response": "steering_loop",
    "measure_weave": "steering_loop", "predict_limit_cycle": "steering_loop",
    "saturation_gain": "steering_loop", "steering_report": "steering_loop", "SteeringPlant": "steering_loop",
    "TUNED_DESIGN": "steering_loop", "yaw_rates": "steering_loop",
    "compare_gains": "tracking", "track_route": "tracking", "turn_route": "tracking",
    "closed_loop_report": "transfer", "DERIVATIVE_FILTER_N": "transfer", "standard_pid_tf": "transfer",
    "window_pid_tf": "transfer",
    "reaction_curve": "tuning", "ultimate_gain": "tuning", "ziegler_nichols": "tuning",
    "ziegler_nichols_open_loop": "tuning", "ZN_RULES": "tuning",
    "DT": "vehicle", "heading_plant": "vehicle", "speed_plant": "vehicle", "step": "vehicle",
    "VehicleState": "vehicle",
    "controls_to_wheel_targets": "whill", "WHILL_C2": "whill", "WhillC2": "whill",
})
