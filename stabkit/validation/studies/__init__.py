"""The studies of the validation pages (grid convergence, closed-form limits, independent
paths, the seed papers' models): each module computes its page's sections as blocks
(:func:`stabkit.validation.render.markdown`, and case tables) for the results file; the
scripts in ``scripts/`` run them, save the figures and write the pages."""
