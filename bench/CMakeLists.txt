# benchmark targets: filled in by the bench work
