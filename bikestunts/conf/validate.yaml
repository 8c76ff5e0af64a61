# bikestunts-validate [docs=docs]
# The options of bikestunts-validate (the Whipple benchmark report and plot).
docs: docs          # folder for validation.md and whipple_eigenvalues.png
