action: role_twice
class: stick
bones:
  head: [{tilt: 30, frames: 10}]
  spine: [{swivel: 10, frames: 5}]
  head: [{tilt: -30, frames: 10}]
