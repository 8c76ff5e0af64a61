import sys
sys.argv = [sys.argv[0], '{"wrist": 250, "elbow": 500}']
exec(open('/tmp/stunts/hop_diag.py').read().split('for steer in')[0])
print(run(0.8, 'hold', pedal=True, verbose=True))
