# The ODROID "upper brain" (LIDAR, camera goal tracking, point clouds, navigation): not started yet.
