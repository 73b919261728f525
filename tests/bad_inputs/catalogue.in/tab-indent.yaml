name: t
convention: planar
joints:
	- {type: revolute}
