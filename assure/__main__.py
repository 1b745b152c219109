import sys

from assure.cli import main

sys.exit(main())
