"""Monte Carlo campaigns of refueling approaches (issue 14): a campaign file names the parameters to
vary and their distributions; every approach is one run of the refueling simulation
(examples/refueling_sim.cpp), flown on Dask distributed workers; results are kept per approach as
they finish, so that the same command resumes an interrupted campaign; a summary and plots close it.

Stages, one module each, data in one direction:
  plan       the campaign file -> the approaches (every approach's values, drawn from the seed)
  simulator  what a worker does with one approach (a `refueling_sim --serve` process per worker)
  store      the results folder: the campaign's identity, one line per finished approach
  run        the Dask cluster, the progress bar, resuming
  report     the summary table, the sensitivities and the plots
Usage: examples/README-campaign.md.
"""
