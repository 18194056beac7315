"""``python -m windtunnel …``: the ``windtunnel`` command (where its script is not on the PATH)."""
if __name__ == "__main__":   # (a process that imports the main module, as multiprocessing's spawn does, runs nothing)
    from .cli import main
    main()
