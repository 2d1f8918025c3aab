"""Robots as event sources and action sinks of the dialogue's port (paper §4): one `Robot`
interface, adapters chosen by name (`pepper`, `local`, `scene`), and the live run that joins a
robot's camera and microphone to the controller and its actions back to the robot.
See docs/ROBOT.md."""
