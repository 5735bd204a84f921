# robots: being written (physics helper)
