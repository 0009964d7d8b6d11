# The README's two commands: `make demo` (set up + the paper's experiments) and `make test`
# (set up + every test). Both are idempotent and fast when everything is in place.
.PHONY: demo test test-sanitize setup clean
demo:
	./scripts/demo.sh
test:
	./scripts/test.sh
test-sanitize:
	./scripts/test.sh --sanitize
setup:
	./scripts/bootstrap.sh
clean:
	rm -rf build out
