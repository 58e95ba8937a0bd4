#!/usr/bin/env python3
"""Independent check of the ULog test fixtures, written from the PX4 "ULog File Format"
specification with nothing but the struct module. It prints the message counts per type and
topic, dropouts, parameters, the first and last sensor_combined and vehicle_attitude values (with
yaw/pitch/roll from the quaternion), the mean specific force over the first 2 s and the distinct
magnetometer times; tests/io/ulog/ulog_sample_test.cc compares the C++ reader to these numbers.

Usage: python3 check_ulog.py sample.ulg
"""
import struct, sys, math, collections

BASIC = {'int8_t':('b',1),'uint8_t':('B',1),'int16_t':('h',2),'uint16_t':('H',2),
         'int32_t':('i',4),'uint32_t':('I',4),'int64_t':('q',8),'uint64_t':('Q',8),
         'float':('f',4),'double':('d',8),'bool':('?',1),'char':('c',1)}

def main(path):
    b = open(path,'rb').read()
    assert b[:7] == b'ULog\x01\x12\x35'
    version = b[7]; t0 = struct.unpack_from('<Q', b, 8)[0]
    print('version', version, 't0_us', t0, 'size', len(b))
    pos = 16
    formats = {}; subs = {}; counts = collections.Counter(); types = collections.Counter()
    appended = []; params = {}; info = {}; dropouts = []; data = collections.defaultdict(list)
    def boundaries():
        return [o for o in appended if o > 0]
    while pos + 3 <= len(b):
        size, typ = struct.unpack_from('<HB', b, pos)
        nb = [o for o in boundaries() if o > pos]
        end = pos + 3 + size
        if nb and end > nb[0]:
            print('message at', pos, 'cut by appended offset', nb[0]); pos = nb[0]; continue
        if end > len(b):
            print('truncated tail at', pos); break
        body = b[pos+3:end]; t = chr(typ); types[t] += 1
        if t == 'B':
            compat = body[0:8]; incompat = body[8:16]
            appended = list(struct.unpack_from('<3Q', body, 16))
            print('flag bits compat', compat.hex(), 'incompat', incompat.hex(), 'appended', appended)
        elif t == 'F':
            s = body.decode(); name, fields = s.split(':', 1)
            formats[name] = [f.split(' ') for f in fields.split(';') if f]
        elif t == 'I':
            kl = body[0]; key = body[1:1+kl].decode(); info[key] = body[1+kl:]
        elif t == 'P':
            kl = body[0]; key = body[1:1+kl].decode(); ty, nm = key.split(' ')
            v = body[1+kl:]
            params[nm] = struct.unpack('<i', v)[0] if ty == 'int32_t' else struct.unpack('<f', v)[0]
        elif t == 'A':
            mid, msg_id = struct.unpack_from('<BH', body, 0); subs[msg_id] = (body[3:].decode(), mid)
        elif t == 'D':
            msg_id = struct.unpack_from('<H', body, 0)[0]
            name, mid = subs[msg_id]; counts[(name, mid)] += 1
            data[(name, mid)].append((pos, body[2:]))
        elif t == 'O':
            dropouts.append((pos, struct.unpack('<H', body)[0]))
        pos = end
    print('types', dict(types))
    print('end pos', pos, 'bytes left', len(b) - pos)
    print('dropouts', len(dropouts), 'total ms', sum(d for _, d in dropouts), dropouts[:5])
    print('params', len(params))
    for k in sorted(counts): print('  count', k, counts[k])
    return formats, data, params, info

def layout(formats, name):
    """[(field, type, count, offset)] flattened one level."""
    off = 0; out = []
    for ty, fname in formats[name]:
        n = 1
        if '[' in ty: ty, n = ty[:-1].split('['); n = int(n)
        if ty in BASIC: sz = BASIC[ty][1]
        else: sz = size_of(formats, ty)
        out.append((fname, ty, n, off)); off += sz * n
    return out

def size_of(formats, name):
    return sum((BASIC[ty][1] if ty in BASIC else size_of(formats, ty)) * n for _, ty, n, _ in layout(formats, name))

def get(formats, name, payload, field):
    for fname, ty, n, off in layout(formats, name):
        if fname == field:
            c, sz = BASIC[ty]
            v = struct.unpack_from('<%d%s' % (n, c), payload, off)
            return v if n > 1 else v[0]
    raise KeyError(field)

def report(path):
    formats, data, params, info = main(path)
    for k in ('sensor_combined', 'vehicle_attitude', 'vehicle_magnetometer'):
        if k in formats: print(k, formats[k])
    sc = data[('sensor_combined', 0)]
    print('sensor_combined size', size_of(formats, 'sensor_combined'), 'payload', len(sc[0][1]))
    for i in (0, 1, len(sc) - 1):
        p = sc[i][1]
        print(' sc', i, 'offset', sc[i][0], 'ts', get(formats,'sensor_combined',p,'timestamp'),
              'gyro', get(formats,'sensor_combined',p,'gyro_rad'),
              'acc', get(formats,'sensor_combined',p,'accelerometer_m_s2'),
              'accrel', get(formats,'sensor_combined',p,'accelerometer_timestamp_relative'))
    # mean specific force norm over the first 2 s
    t_first = get(formats,'sensor_combined',sc[0][1],'timestamp')
    norms = [math.sqrt(sum(a*a for a in get(formats,'sensor_combined',p,'accelerometer_m_s2')))
             for _, p in sc if get(formats,'sensor_combined',p,'timestamp') < t_first + 2e6]
    print('n first 2 s', len(norms), 'mean |f|', sum(norms)/len(norms))
    va = data[('vehicle_attitude', 0)]
    for i in (0, len(va) - 1):
        p = va[i][1]
        print(' att', i, 'ts', get(formats,'vehicle_attitude',p,'timestamp'), 'q', get(formats,'vehicle_attitude',p,'q'))
    for k in list(params)[:3]: print(' param', k, params[k])
    for k in ('SENS_BOARD_ROT', 'CAL_ACC0_XOFF', 'SDLOG_MODE', 'MC_ROLL_P'):
        if k in params: print(' param', k, repr(params[k]))
    for k in info: print(' info', k, info[k][:40])

def extra(path):
    b = open(path, 'rb').read()
    formats, data, params, info = main(path)
    # parameters in the definitions section (before the first A/L/C) and later
    pos = 16; defs = True; n_def = 0; n_data = 0; changes = []
    while pos + 3 <= len(b):
        size, typ = struct.unpack_from('<HB', b, pos); t = chr(typ)
        if t in 'ALC': defs = False
        if t == 'P':
            kl = b[pos+3]; key = b[pos+4:pos+4+kl].decode()
            if defs: n_def += 1
            else: n_data += 1; changes.append(key)
        pos += 3 + size
    print('P in definitions', n_def, 'in data', n_data, changes[:8])
    sc = data[('sensor_combined', 0)]
    mag_times = []
    for _, p in sc:
        ts = get(formats, 'sensor_combined', p, 'timestamp')
        rel = get(formats, 'sensor_combined', p, 'magnetometer_timestamp_relative')
        if rel == 0x7fffffff: continue
        t = ts + rel
        if not mag_times or mag_times[-1][0] != t:
            mag_times.append((t, get(formats, 'sensor_combined', p, 'magnetometer_ga')))
    print('distinct magnetometer times', len(mag_times), 'first', mag_times[0])
    rels = set(get(formats, 'sensor_combined', p, 'accelerometer_timestamp_relative') for _, p in sc)
    print('accel relative values', sorted(rels)[:10])
    allnorm = [math.sqrt(sum(a*a for a in get(formats,'sensor_combined',p,'accelerometer_m_s2'))) for _, p in sc]
    print('mean |f| whole log', sum(allnorm)/len(allnorm))
    va = data[('vehicle_attitude', 0)]
    for i in (0, len(va) - 1):
        w, x, y, z = get(formats, 'vehicle_attitude', va[i][1], 'q')
        n = math.sqrt(w*w+x*x+y*y+z*z); w, x, y, z = w/n, x/n, y/n, z/n
        roll = math.atan2(2*(w*x + y*z), 1 - 2*(x*x + y*y))
        pitch = math.asin(max(-1, min(1, 2*(w*y - z*x))))
        yaw = math.atan2(2*(w*z + x*y), 1 - 2*(y*y + z*z)) % (2*math.pi)
        print(' att', i, 't', get(formats,'vehicle_attitude',va[i][1],'timestamp'),
              'yaw/pitch/roll deg %.9f %.9f %.9f' % (math.degrees(yaw), math.degrees(pitch), math.degrees(roll)))

if __name__ == '__main__':
    report(sys.argv[1])
    extra(sys.argv[1])
