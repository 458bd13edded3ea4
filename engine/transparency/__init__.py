"""Task transparency in learning by demonstration (seed 002): a pure library.

Spatial relations grounded as Gaussians (`relations`), beliefs (`beliefs`), move-action
segmentation (`demonstration`), consistent goals (`goals`, Algorithm 4.1), partial-order
plans (`plans`, Algorithms 5.1-5.3), Nelder-Mead placement (`placement`), the
clarification dialogue (`clarify`) and the task-learning state and its transitions
(`learning`); a relation's written, canonical and spoken forms are `common.relation_forms`,
and the study's goal distance `studies.transparency.goal_distance`. No I/O except loading data files;
randomness only through seeds. The engine's `tasks` subsystem (`engine.tasks`) and the goal
manager's placing are built on it.
"""
