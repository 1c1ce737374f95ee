"""A stepping interface to the simulated campus: ``reset(route, condition, seed)``, then ``step(st, th)``.

One step is one frame of the data set (4 Hz, paper Section III-B). Within it the joystick command is held
while the WHILL ([ipclab.control.vehicle.step][], the only vehicle model), the IMU, the heading EKF and the
odometry run at ``ipclab.sim.sensors.IMU_RATE``; at the end of the frame the traffic moves, the LiDAR
scans and the GNSS fixes. The [Observation][ipclab.sim.env.Observation] holds what the vehicle's sensors
report (the inputs of DeepIPCv2: scan, GNSS, EKF heading, wheel speeds) and what only a simulator knows (true
pose, labels, collision and off-road flags). An episode reset with ``camera=True`` also renders the front
camera's frame ([ipclab.sim.camera][]) into ``Observation.image``, for the camera-LiDAR baselines; without
it nothing is rendered and no random stream changes.

The recorder ([ipclab.sim.record][]) drives it with [ipclab.sim.expert.Expert][]; a closed-loop test
drives it with a trained model ([ipclab.deepipcv2.policy.DeepIPCv2Driver][]) through the same two calls.

A north-up picture of the campus, [top_view][ipclab.sim.topview.top_view], lives in
[ipclab.sim.topview][].
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ipclab.control.vehicle import DT, VehicleState
from ipclab.control.vehicle import step as vehicle_step
from ipclab.control.whill import WHILL_C2, WhillC2
from ipclab.dataset.layout import condition_group
from ipclab.route.geodesy import wrap_angle
from ipclab.route.gnss import DEFAULT_GNSS_MODE
from ipclab.sim.actors import footprints
from ipclab.sim.expert import EGO_FRONT, EGO_HALF_WIDTH, Expert, ExpertAction
from ipclab.sim.geometry import rectangle_corners
from ipclab.sim.lidar import Lidar, LidarConfig
from ipclab.sim.roads import TRIM
from ipclab.sim.sensors import IMU_RATE, SensorReadings, SensorSuite
from ipclab.sim.situations import Situation, place_situations
from ipclab.sim.traffic import Traffic
from ipclab.sim.world import World

if TYPE_CHECKING:
    from ipclab.sim.camera import CameraConfig

EGO_LENGTH = 0.985  # [m] WHILL Model C2 overall length (spec sheet)
EGO_WIDTH = 2 * EGO_HALF_WIDTH  # [m] WHILL Model C2 overall width (0.554 m on the spec sheet)
EGO_HEIGHT = 1.9  # [m] LiDAR mast top; anything whose bottom is lower can be hit
EGO_CENTRE_FORWARD = EGO_FRONT - EGO_LENGTH / 2  # [m] footprint centre ahead of the pose point
SUBSTEPS = round(DT * IMU_RATE)  # IMU periods per frame (5 at 20 Hz)
FINISH_DISTANCE = 1.0  # [m] the route is done when the vehicle is this close to its end along the path
FRAME_LIMIT_FACTOR = 3.0  # an expert drive stops after this many times its cruise-speed frame count (+ 40)
STEEL_KINDS = ("car", "truck")  # actors (parked or moving) whose steel disturbs the magnetometer


@dataclass
class Observation:
    """What one frame gives.

    Attributes
    ----------
    frame : int
        Frame index since [CampusEnv.reset][ipclab.sim.env.CampusEnv.reset] (0 = the reset observation).
    time : float
        Seconds since the start [s].
    points : ndarray, shape (N, 4), float32
        LiDAR points in the ego frame (x right, y forward, z up; origin at the LiDAR) and intensity.
    labels : ndarray, shape (N,), uint32
        SemanticKITTI raw label of each point.
    classes : ndarray, shape (N,), int64
        Learning class 0..19 of each point (the ``lidseg`` of the data set).
    instances : ndarray, shape (N,), uint32
        Object id of each point (0 = stuff).
    sensors : SensorReadings
        GNSS fix, IMU samples of the frame, EKF heading, measured wheels, odometry.
    state : VehicleState
        True pose and wheel speeds.
    collision : bool
        The WHILL's footprint touched a static object or an actor during the frame.
    off_road : bool
        A corner of the footprint is on ground other than road.
    done : bool
        Within ``FINISH_DISTANCE`` of the route's end.
    progress : float
        Arc length of the route at the vehicle [m].
    lateral_offset : float
        Signed distance of the pose point from the route's lane-centre path [m], positive to the left.
    heading_error : float
        Vehicle heading minus the path's heading there [rad], wrapped to [-pi, pi).
    image : ndarray, shape (128, 256, 3), uint8, or None
        The front camera's RGB frame ([Camera.render][ipclab.sim.camera.Camera.render]) of the true pose and
        the frame's traffic, when the episode was reset with ``camera``; None otherwise.
    """

    frame: int
    time: float
    points: np.ndarray
    labels: np.ndarray
    classes: np.ndarray
    instances: np.ndarray
    sensors: SensorReadings
    state: VehicleState
    collision: bool = False
    off_road: bool = False
    done: bool = False
    progress: float = 0.0
    lateral_offset: float = 0.0
    heading_error: float = 0.0
    image: np.ndarray | None = None

    @property
    def latitude(self) -> float:
        """GNSS latitude [deg]."""
        return self.sensors.gnss.latitude

    @property
    def longitude(self) -> float:
        """GNSS longitude [deg]."""
        return self.sensors.gnss.longitude

    @property
    def heading(self) -> float:
        """EKF heading [rad, CCW from north]: the theta_ro of Eq. 12."""
        return self.sensors.ekf_heading

    @property
    def wheel_speeds(self) -> np.ndarray:
        """Measured (w_l, w_r) in rad/s, shape (2,)."""
        return self.sensors.wheels


class CampusEnv:
    """The campus, its traffic, the WHILL and its sensors, stepped at 4 Hz.

    Parameters
    ----------
    world : World or str
        A generated world, or an area name (``"train_val"``, ``"test"``) generated with ``world_seed``.
    world_seed : int
        Seed of the world when ``world`` is an area name.
    lidar_config : LidarConfig, optional
    gnss_mode : str
        Key of ``ipclab.route.gnss.GNSS_MODES``.
    params : WhillC2
    scan : bool
        Cast LiDAR scans (False skips them: an empty cloud, for fast driving tests).
    """

    def __init__(self, world: World | str = "train_val", world_seed: int = 0,
                 lidar_config: LidarConfig | None = None, gnss_mode: str = DEFAULT_GNSS_MODE,
                 params: WhillC2 = WHILL_C2, scan: bool = True) -> None:
        self.world = World.generate(world, world_seed) if isinstance(world, str) else world
        self.lidar_config = lidar_config or LidarConfig()
        self.gnss_mode = gnss_mode
        self.params = params
        self.scan_enabled = bool(scan)
        self.route = None
        self.traffic = None
        self.state: VehicleState | None = None
        self.camera = None  # the episode's front camera (reset with camera=True), else None
        self.frame = -1

    # -- episode -------------------------------------------------------------------------------------------
    def reset(self, route, condition: str = "noon", seed: int | np.random.SeedSequence = 0,
              situations: Sequence[Situation] = (), camera: bool | CameraConfig = False) -> Observation:
        """Place the WHILL, standing, at the start of ``route`` and return the first observation.

        Parameters
        ----------
        route : ipclab.sim.roads.Route
            A route of this world (``world.make_routes``); its GNSS points are ``route.gnss()``.
        condition : str
            ``noon``, ``evening``, ``night`` or a test recording ``noon0`` .. ``night2`` (traffic density).
        seed : int or SeedSequence
            Seeds traffic, LiDAR noise and sensor noise (independent streams).
        situations : sequence of Situation
            Staged encounters along the route ([`ipclab.sim.situations`][ipclab.sim.situations]), added to the
            traffic.
        camera : bool or CameraConfig
            Render the front camera (this config, or the default one) into every ``Observation.image`` of the
            episode. Its noise depends only on (``seed``, frame): the stream is a sibling of ``seed``'s
            (spawn key + ``CAMERA_STREAM``, as a recording's), so the other streams are unchanged.

        Returns
        -------
        Observation
            Frame 0.
        """
        if not hasattr(route, "xy") or np.asarray(route.xy).ndim != 2:
            raise ValueError(f"route must be a Route of this world (with .xy), got {type(route).__name__}")
        if condition_group(condition) not in ("noon", "evening", "night"):
            raise ValueError(f"condition must be noon, evening or night (optionally + a digit), "
                             f"got {condition!r}")
        seq = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(int(seed))
        traffic_seq, lidar_seq, sensor_seq = seq.spawn(3)
        self.route = route
        self.condition = condition
        self._path = np.asarray(route.xy, dtype=np.float64)
        self._s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(self._path, axis=0).T))])
        seg = np.diff(self._path, axis=0)
        self._path_heading = np.arctan2(-seg[:, 0], seg[:, 1])  # heading of segment k -> k + 1
        # path points inside an intersection: within TRIM of its centre, where lanes end and connectors run
        nodes = np.asarray(self.world.nodes, dtype=np.float64).reshape(-1, 2)
        gaps = np.hypot(self._path[:, None, 0] - nodes[None, :, 0],
                        self._path[:, None, 1] - nodes[None, :, 1])
        near_node = gaps.min(axis=1) if len(nodes) else np.full(len(self._path), np.inf)
        self._junction = near_node < TRIM
        self._k = 0
        x, y, heading = route.start_pose
        self.state = VehicleState(x, y, heading, 0.0, 0.0, params=self.params)
        self.traffic = Traffic(self.world, condition, seed=int(traffic_seq.generate_state(1)[0]),
                               ego=(x, y, heading))
        self.situations = tuple(situations)
        place_situations(self.traffic, route, self.situations)
        self.lidar = Lidar(self.lidar_config, seed=int(lidar_seq.generate_state(1)[0]))
        self.sensors = SensorSuite(self.world.to_gnss, sensor_seq, self.gnss_mode, params=self.params)
        self.sensors.start(self.state, self._steel())
        self.camera = None
        if camera:
            from ipclab.sim.camera import CAMERA_STREAM, Camera, CameraConfig  # deferred: camera drivers only

            if not (camera is True or isinstance(camera, CameraConfig)):
                raise TypeError(f"camera must be a bool or a CameraConfig, got {type(camera).__name__}")
            sibling = np.random.SeedSequence(seq.entropy, spawn_key=(*seq.spawn_key, CAMERA_STREAM))
            self.camera = Camera(None if camera is True else camera, seed=int(sibling.generate_state(1)[0]))
        self.frame = 0
        self.time = 0.0
        return self._observe(collision=self._collides(self.state))

    def _steel(self) -> np.ndarray:
        """(K, 2) positions of the vehicles around, for the magnetometer's disturbance."""
        xy = [(a.x, a.y) for a in self.traffic.actors if a.kind in STEEL_KINDS]
        return np.asarray(xy, dtype=np.float64).reshape(-1, 2)

    def step(self, steering: float, throttle: float) -> Observation:
        """Hold (steering, throttle) for one frame (0.25 s) and return the next observation.

        Parameters
        ----------
        steering : float
            [-1, 1], positive = left (saturated by the vehicle).
        throttle : float
            [0, 1] (saturated).

        Returns
        -------
        Observation
        """
        if self.state is None:
            raise RuntimeError("call reset(route, condition, seed) before step()")
        for name, value in (("steering", steering), ("throttle", throttle)):
            if not math.isfinite(float(value)):
                raise ValueError(f"{name} must be finite, got {value}")
        dt = DT / SUBSTEPS
        steel = self._steel()
        collision = False
        for _ in range(SUBSTEPS):
            new = vehicle_step(self.state, float(steering), float(throttle), dt, self.params)
            self.sensors.imu_step(self.state, new, dt, steel)
            self.state = new
            collision |= self._collides_static(new)
        self.traffic.step(DT, ego=(self.state.x, self.state.y, self.state.heading))
        collision |= self._collides(self.state)
        self.frame += 1
        self.time += DT
        return self._observe(collision)

    # -- checks --------------------------------------------------------------------------------------------
    def footprint(self, state: VehicleState | None = None) -> tuple[float, float, float]:
        """Centre (x, y) [m] and heading [rad] of the WHILL's footprint rectangle."""
        s = self.state if state is None else state
        c = EGO_CENTRE_FORWARD
        return s.x - c * math.sin(s.heading), s.y + c * math.cos(s.heading), s.heading

    def _collides_static(self, state: VehicleState) -> bool:
        cx, cy, h = self.footprint(state)
        return self.world.collides(cx, cy, h, EGO_LENGTH, EGO_WIDTH, height=EGO_HEIGHT)

    def _collides(self, state: VehicleState) -> bool:
        cx, cy, h = self.footprint(state)
        return self._collides_static(state) or bool(self.traffic.collides(cx, cy, h, EGO_LENGTH, EGO_WIDTH))

    def predict(self, steering: float, throttle: float, state: VehicleState | None = None) -> VehicleState:
        """The vehicle one frame after ``state`` (default now) under (steering, throttle), nothing else moved.

        The same vehicle model and substeps as [`step`][ipclab.sim.env.CampusEnv.step], without sensors or
        traffic: what a safety driver foresees of a command before it takes effect.
        """
        s = self.state if state is None else state
        dt = DT / SUBSTEPS
        for _ in range(SUBSTEPS):
            s = vehicle_step(s, float(steering), float(throttle), dt, self.params)
        return s

    def obstacle_within(self, clearance: float, state: VehicleState | None = None,
                        t: float = 0.0) -> str | None:
        """What comes within ``clearance`` [m] of the footprint's front and sides, or None.

        The footprint (of ``state``, default now) is grown by ``clearance`` on both sides and at the front
        (not at the back: what follows the vehicle is not in its way). Road users are taken where they will
        be ``t`` seconds from now, moving on along their tracks
        ([`Traffic.predict`][ipclab.sim.traffic.Traffic.predict]). Returns ``"static"`` for a static object
        whose bottom is below ``EGO_HEIGHT``, an actor's kind (``"car"``, ``"person"``, ...) for a road user.
        """
        s = self.state if state is None else state
        cx, cy, h = self.footprint(s)
        cx, cy = cx - 0.5 * clearance * math.sin(h), cy + 0.5 * clearance * math.cos(h)
        length, width = EGO_LENGTH + clearance, EGO_WIDTH + 2 * clearance
        if self.world.collides(cx, cy, h, length, width, height=EGO_HEIGHT):
            return "static"
        actors = self.traffic.actors
        near = [i for i, a in enumerate(actors)
                if math.hypot(a.x - cx, a.y - cy) <= 0.5 * (a.length + length + width) + a.speed * t]
        if not near:
            return None
        poses = self.traffic.predict(t, np.array(near))
        hit = footprints([actors[i] for i in near], poses).overlaps_rectangle(cx, cy, h, length, width)
        return actors[near[int(np.argmax(hit))]].kind if hit.any() else None

    def route_offset(self, state: VehicleState | None = None) -> tuple[float, float]:
        """(lateral offset [m], positive left; heading error [rad]) of ``state`` from the route's path.

        Searched near the vehicle's current progress along the path, so a route that passes a place twice
        is measured against the stretch being driven.
        """
        s = self.state if state is None else state
        return self._offset(s, self._nearest(s, self._k))

    def _nearest(self, s: VehicleState, k: int) -> int:
        lo, hi = max(k - 8, 0), min(k + 80, len(self._path))
        d = np.hypot(self._path[lo:hi, 0] - s.x, self._path[lo:hi, 1] - s.y)
        return lo + int(np.argmin(d))

    def _offset(self, s: VehicleState, k: int) -> tuple[float, float]:
        j = min(k, len(self._path_heading) - 1)
        h = float(self._path_heading[j])
        dx, dy = s.x - self._path[j, 0], s.y - self._path[j, 1]
        along = -dx * math.sin(h) + dy * math.cos(h)
        if j > 0 and along < 0.0:  # behind this segment's start: measure against the previous segment
            j -= 1
            h = float(self._path_heading[j])
            dx, dy = s.x - self._path[j, 0], s.y - self._path[j, 1]
        lateral = -(dx * math.cos(h) + dy * math.sin(h))  # left normal of heading h is (-cos h, -sin h)
        return float(lateral), float(wrap_angle(s.heading - h))

    def lane_extent(self, state: VehicleState | None = None) -> tuple[float, float, bool]:
        """Where the footprint of ``state`` (default now) lies across the route's lane.

        Returns
        -------
        (left, right, junction) : (float, float, bool)
            The largest and the smallest signed offset of the footprint's four corners from the lane-centre
            path [m], positive to the left (so ``right`` is negative for a footprint on the centre), and
            whether the stretch of path beside the vehicle crosses an intersection (within
            ``ipclab.sim.roads.TRIM`` of its centre). Outside an intersection the road's centreline lies at
            ``-ipclab.sim.roads.LANE_OFFSET`` (left-hand traffic: the oncoming lane is on the right) and the
            kerb at ``+LANE_OFFSET``.
        """
        s = self.state if state is None else state
        k = self._nearest(s, self._k)
        j = min(k, len(self._path_heading) - 1)
        h = float(self._path_heading[j])
        corners = rectangle_corners(*self.footprint(s), EGO_LENGTH, EGO_WIDTH)
        dx, dy = corners[:, 0] - self._path[j, 0], corners[:, 1] - self._path[j, 1]
        lateral = -(dx * math.cos(h) + dy * math.sin(h))  # left normal of heading h is (-cos h, -sin h)
        return float(lateral.max()), float(lateral.min()), bool(self._junction[k])

    def off_road(self, state: VehicleState | None = None) -> bool:
        """Whether any corner of the footprint is on ground other than road (raw label 40)."""
        corners = rectangle_corners(*self.footprint(state), EGO_LENGTH, EGO_WIDTH)
        return not bool(np.all(self.world.on_road(corners[:, 0], corners[:, 1])))

    def _progress(self) -> float:
        self._k = self._nearest(self.state, self._k)
        return float(self._s[self._k])

    def _observe(self, collision: bool) -> Observation:
        readings = self.sensors.frame(self.state)
        s = self.state
        if self.scan_enabled:
            scan = self.lidar.scan(self.world, (s.x, s.y, s.heading), self.traffic, frame=self.frame,
                                   condition=self.condition)
            points, labels, classes, instances = scan.points, scan.labels, scan.classes, scan.instances
        else:
            points, labels = np.zeros((0, 4), np.float32), np.zeros(0, np.uint32)
            classes, instances = np.zeros(0, np.int64), np.zeros(0, np.uint32)
        progress = self._progress()
        done = self._s[-1] - progress <= FINISH_DISTANCE
        lateral, heading_error = self._offset(s, self._k)
        image = None if self.camera is None else self.camera.render(
            self.world, (s.x, s.y, s.heading), self.traffic, self.condition, self.frame)
        return Observation(self.frame, self.time, points, labels, classes, instances, readings, s,
                           collision=bool(collision), off_road=self.off_road(), done=bool(done),
                           progress=progress, lateral_offset=lateral, heading_error=heading_error,
                           image=image)


def expert_rollout(env: CampusEnv, route, condition: str = "noon", seed: int | np.random.SeedSequence = 0,
                 max_frames: int | None = None) -> Iterator[tuple[Observation, ExpertAction]]:
    """Drive ``route`` with the expert, yielding each frame's observation and the joystick output for it.

    The expert reads the route only as GNSS points ([ipclab.sim.expert.plan_path][]). Streams: the
    environment and the expert each get a child of ``seed``. Stops after the frame that reaches the end, after
    ``max_frames``, or after ``FRAME_LIMIT_FACTOR`` times the frames the route takes at cruise speed.

    Yields
    ------
    (Observation, ExpertAction)
        Frame k's observation and the expert's (steering, throttle) decided on it, applied until frame k + 1.
    """
    seq = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(int(seed))
    env_seed, expert_seed = seq.spawn(2)
    obs = env.reset(route, condition, seed=env_seed)
    expert = Expert.from_gnss(env.world, *route.gnss(), params=env.params, seed=expert_seed)
    limit = math.ceil(route.length / (env.params.max_speed * DT) * FRAME_LIMIT_FACTOR) + 40
    if max_frames is not None:
        limit = min(limit, int(max_frames))
    for _ in range(limit):
        action = expert.act(obs.state, env.world, env.traffic)
        yield obs, action
        if obs.done:
            return
        obs = env.step(action.steering, action.throttle)
